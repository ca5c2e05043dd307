package org.treps.kiosk;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.treps.render.viewer.Canvases;

/**
 * {@link KioskSoakTest}'s rig twin: a real locked kiosk fusing three looped replays (the arc walk's cam0, cam1 and
 * cam2 with their rig.properties) with {@code --room-light on}, so that the fused tracker's camera threads and the
 * room light's listeners on them run for the whole soak. Once a minute camera 1's folder is taken away until the
 * tracker has tried to re-open it once, then given back: it must say so, come back, and the kiosk must go on tracking
 * with the other two meanwhile. Sampled and judged as KioskSoakTest ({@link KioskSoak}); not in the default suite:
 * {@code scripts/soak-kiosk.sh --rig} runs it.
 */
class RigKioskSoakTest {
    private static final Path ARC = Path.of("src/test/resources/track/multicam_arc");
    private static final int UNPLUGGED = 1;
    private static final String LOST = "camera " + UNPLUGGED + ": ", BACK = "camera " + UNPLUGGED + " is back";
    @TempDir Path dir;
    private int unplugs, lostWhileTracking;

    @Test void aLoopedRigKioskWithRoomLightNeitherGrowsNorSlowsDown() throws Exception {
        Assumptions.assumeTrue(Canvases.displayAvailable(), "the kiosk needs an X display (run under xvfb-run)");
        double minutes = KioskSoak.minutes();
        Path out = Files.createDirectories(Path.of("target", "soak"));
        List<Path> replays = new ArrayList<>();
        for (int c = 0; c < 3; c++) replays.add(copy(ARC.resolve("cam" + c), dir.resolve("cam" + c)));
        List<KioskSoak.Sample> samples;
        String closed;
        List<String> log;
        try (KioskProcess k = KioskProcess.startFused(dir, ARC.resolve("rig.properties").toAbsolutePath(), replays, List.of("--room-light", "on"))) {
            k.awaitLog("window open: ", 0, 300);
            int on = k.awaitLog("head tracking is on", 0, 120).index();
            k.awaitLog("room light: ", 0, 120);
            samples = KioskSoak.sample(k, minutes, on, (kiosk, after) -> unplugAndReplug(kiosk, replays.get(UNPLUGGED), after));
            closed = KioskSoak.closeAndWatchForLateCrash(k);
            log = Files.readAllLines(k.log(), StandardCharsets.UTF_8);
            Files.write(out.resolve("rig-kiosk-soak-log.txt"), log);
            // the other cameras went on all along: the kiosk's tracking never went off (the sweep never took over)
            assertThat(log.subList(on + 1, log.size())).as("the kiosk's log after tracking came on").noneMatch(l -> l.contains("head tracking is off"));
        }
        long lost = log.stream().filter(l -> l.contains(LOST)).count(), back = log.stream().filter(l -> l.contains(BACK)).count();
        StringBuilder notes = new StringBuilder(String.format(java.util.Locale.ROOT,
                "camera %d unplugged %d times: %d \"%s...\" lines (failures and failed re-opens), %d \"%s\"; tracking on during %d of %d gaps%n",
                UNPLUGGED, unplugs, lost, LOST, back, BACK, lostWhileTracking, unplugs));
        log.stream().filter(l -> l.contains("room light")).forEach(l -> notes.append(l).append('\n'));
        notes.append("close: ").append(closed).append('\n');
        KioskSoak.report(samples, KioskSoak.warmUp(minutes), out, "rig-kiosk-soak", notes.toString());
        // "back" once per unplug: not also before each re-open that failed (it was, until the soak caught it)
        assertThat(back).as("camera %d came back once after every unplug", UNPLUGGED).isEqualTo(unplugs);
        assertThat(lostWhileTracking).as("the kiosk tracked with the other cameras while camera %d was away", UNPLUGGED).isEqualTo(unplugs);
    }

    /**
     * Takes the camera's folder away until the tracker has said it lost it and failed one re-open (two lines), checks the
     * kiosk still tracks then, gives the folder back and waits until the tracker says the camera is back.
     */
    private int unplugAndReplug(KioskProcess k, Path camera, int after) throws Exception {
        Path away = camera.resolveSibling(camera.getFileName() + "-unplugged");
        Files.move(camera, away);
        unplugs++;
        KioskProcess.LogLine lost = k.awaitLog(LOST, after, 30);
        KioskProcess.LogLine reopenFailed = k.awaitLog(LOST, lost.index() + 1, 30);
        // a status written after the re-open failed: the other two cameras' frames still drive the view
        if (k.awaitStatus(s -> java.time.Instant.parse(KioskProcess.field(s, "updated")).isAfter(reopenFailed.time()), 10).contains("\"tracking\": true"))
            lostWhileTracking++;
        Files.move(away, camera);
        return k.awaitLog(BACK, reopenFailed.index(), 30).index();
    }

    private static Path copy(Path from, Path to) throws Exception {
        Files.createDirectories(to);
        try (Stream<Path> files = Files.list(from)) {
            for (Path f : files.toList()) Files.copy(f, to.resolve(f.getFileName()));
        }
        return to;
    }
}
