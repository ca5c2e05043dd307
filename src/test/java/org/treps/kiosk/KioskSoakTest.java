package org.treps.kiosk;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.treps.render.viewer.Canvases;

/**
 * The kiosk left running: a real locked kiosk process replays a recording in a loop (and loses its camera once a
 * minute for a few seconds, so the healing path runs too) for {@code treps.soak.minutes} (10 by default, an hour
 * with -Pheavy), sampled every 30 s from outside ({@link KioskSoak}). Not in the default suite:
 * {@code scripts/soak-kiosk.sh} or {@code mvn -Psoak test} runs it. It fails on a trend, fitted by a Theil-Sen line
 * after a warm-up: see docs/performance.md for the thresholds and why they mean "no leak". RigKioskSoakTest is its
 * three-camera, room-light twin.
 */
class KioskSoakTest {
    @TempDir Path dir;

    @Test void aLoopedKioskNeitherGrowsNorSlowsDown() throws Exception {
        Assumptions.assumeTrue(Canvases.displayAvailable(), "the kiosk needs an X display (run under xvfb-run)");
        double minutes = KioskSoak.minutes();
        Path out = Files.createDirectories(Path.of("target", "soak"));
        List<KioskSoak.Sample> samples;
        String closed;
        try (KioskProcess k = KioskProcess.start(dir)) {
            k.awaitLog("window open: ", 0, 300);
            k.awaitLog("head tracking is on", 0, 120);
            // once a minute the camera goes for a moment, and comes back
            samples = KioskSoak.sample(k, minutes, 0, KioskSoakTest::unplugAndReplug);
            closed = KioskSoak.closeAndWatchForLateCrash(k);
        }
        KioskSoak.report(samples, KioskSoak.warmUp(minutes), out, "kiosk-soak", "close: " + closed + "\n");
    }

    private static int unplugAndReplug(KioskProcess k, int after) throws IOException, InterruptedException {
        Path away = k.dir.resolve("unplugged");
        Files.move(k.frames, away);
        KioskProcess.LogLine off = k.awaitLog("head tracking is off", after, 30);
        Files.move(away, k.frames);
        return k.awaitLog("head tracking is on", off.index(), 30).index();
    }
}
