package org.treps.kiosk;

import static org.assertj.core.api.Assertions.assertThat;
import static org.treps.kiosk.KioskProcess.field;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.treps.kiosk.KioskProcess.LogLine;
import org.treps.render.viewer.Canvases;

/**
 * A real kiosk process on two cameras' replays (the arc replay's centre and right cameras, make_multicam_replays.py)
 * with their rig from the settings file: the fused tracker drives it, its status says so, SIGTERM exits 0; a bad
 * rig is refused in one line before any window opens.
 */
class FusedKioskProcessTest {
    private static final Path ARC = Path.of("src/test/resources/track/multicam_arc");
    @TempDir Path dir;
    private KioskProcess k;

    @BeforeEach void needsADisplay() {
        Assumptions.assumeTrue(Canvases.displayAvailable(), "the kiosk needs an X display (run under xvfb-run)");
    }

    @AfterEach void tearDown() {
        if (k != null) k.close();
    }

    /** The arc replay's rig with its centre (0) and right (2) cameras only. */
    private Path twoCameraRig() throws Exception {
        String text = Files.readString(ARC.resolve("rig.properties")).replace("cameras.count=3", "cameras.count=2")
                .replace("cameras.1.", "cameras.x.").replace("cameras.2.", "cameras.1.");
        return Files.writeString(dir.resolve("rig.properties"),
                String.join("\n", text.lines().filter(l -> !l.startsWith("cameras.x.")).toList()) + "\n");
    }

    /** Frames {@code first} to {@code end} of one camera, renumbered from 0 (the stretch where both see the visitor). */
    private Path frames(String camera, int first, int end) throws Exception {
        Path to = Files.createDirectories(dir.resolve(camera));
        for (int i = first; i < end; i++)
            Files.copy(ARC.resolve(camera).resolve(String.format("%04d.jpg", i)), to.resolve(String.format("%04d.jpg", i - first)));
        return to;
    }

    @Test void twoReplaysDriveTheKioskThroughTheFusedTracker() throws Exception {
        Path a = frames("cam0", 120, 170), b = frames("cam2", 120, 170);
        k = KioskProcess.startFused(dir, twoCameraRig(), List.of(a, b), List.of());
        LogLine started = k.awaitLog("kiosk started: ", 0, 120);
        assertThat(started.text()).contains("replays " + a + ", " + b + " fused (looped)");
        LogLine on = k.awaitLog("head tracking is on: frames from replays ", 0, 120);
        assertThat(on.text()).contains("fused");
        k.awaitLog("window open: ", 0, 120);
        // a visitor was seen (by the fused tracker: the only one running), at both cameras' frame rate
        String status = k.awaitStatus(s -> s.contains("\"tracking\": true") && Long.parseLong(field(s, "visitors_total")) >= 1
                && Double.parseDouble(field(s, "tracking_fps")) > 0, 60);
        assertThat(field(status, "source")).contains("fused").contains(a.toString()).contains(b.toString());
        assertThat(field(status, "motion")).isEqualTo("head");
        k.process.destroy();   // SIGTERM
        assertThat(k.process.waitFor(20, TimeUnit.SECONDS)).isTrue();
        assertThat(k.process.exitValue()).as("exit code; output: %s", Files.readString(dir.resolve("kiosk-output.txt"))).isZero();
        k.awaitLog("kiosk stopped: SIGTERM", on.index(), 5);
    }

    @Test void aRigWithTwoCamerasAtOnePoseIsRefusedInOneLine() throws Exception {
        Path a = frames("cam0", 0, 3), b = frames("cam2", 0, 3);
        // the second camera where the first one's defaults put it: a copied pose, not a measured one
        Path rig = Files.writeString(dir.resolve("same.properties"), "cameras.count=2\ncameras.1.yM=0.165\ncameras.1.zM=0.02\n");
        k = KioskProcess.startFused(dir, rig, List.of(a, b), List.of());
        assertThat(k.process.waitFor(60, TimeUnit.SECONDS)).as("refused before any window opens").isTrue();
        String out = Files.readString(dir.resolve("kiosk-output.txt")).strip();
        assertThat(k.process.exitValue()).as(out).isEqualTo(3);
        assertThat(out).doesNotContain("\n").contains(rig.toString()).contains("same pose");
    }

    @Test void moreReplaysThanTheRigHasCamerasAreRefusedInOneLine() throws Exception {
        Path a = frames("cam0", 0, 3), b = frames("cam2", 0, 3);
        k = KioskProcess.startFused(dir, ARC.toAbsolutePath().resolve("rig.properties"), List.of(a, b), List.of());
        assertThat(k.process.waitFor(60, TimeUnit.SECONDS)).isTrue();
        String out = Files.readString(dir.resolve("kiosk-output.txt")).strip();
        assertThat(k.process.exitValue()).as(out).isEqualTo(3);
        assertThat(out).doesNotContain("\n").contains("describes 3 cameras").contains("2 --replay");
    }
}
