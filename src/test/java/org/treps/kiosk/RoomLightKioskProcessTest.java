package org.treps.kiosk;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.opencv.core.Mat;
import org.opencv.imgcodecs.Imgcodecs;
import org.treps.model.CameraRig;
import org.treps.render.viewer.Canvases;
import org.treps.track.roomlight.RigRoomScene;

/**
 * A real {@code treps kiosk SAMPLE --replay ROOM --loop --locked --room-light on} process on the Blender room
 * (src/test/resources/roomlight): its log says it found the three lamps, the strongest from the painting's right
 * and above, and SIGTERM still ends it with exit 0. A rig's kiosk (two cameras' replays of
 * {@link RigRoomScene}) finds the lamps of both cameras, the strongest one the left camera's alone.
 */
class RoomLightKioskProcessTest {
    @TempDir Path dir;
    @TempDir Path room;
    private KioskProcess k;

    @AfterEach void tearDown() {
        if (k != null) k.close();
    }

    @Test void theKioskFindsTheRoomsLampsAndSaysWhereTheStrongestIs() throws Exception {
        Assumptions.assumeTrue(Canvases.displayAvailable(), "the kiosk needs an X display (run under xvfb-run)");
        for (int i = 0; i < 9; i++)
            Files.copy(Path.of("src/test/resources/roomlight/all_on_" + i % 3 + ".png"), room.resolve(String.format(Locale.ROOT, "%04d.png", i)));
        k = KioskProcess.start(dir, KioskProcess.SAMPLE, room, List.of("--room-light", "on"));
        // the warm lamp is at the image's left and top: the painting's right, above (the default camera settings)
        KioskProcess.LogLine found = k.awaitLog("room light: 3 lamps, the strongest from the painting's right and above", 0, 120);
        assertThat(found.text()).contains("linear colour 1.00, 0.6");
        Files.createDirectories(Path.of("target"));
        Files.writeString(Path.of("target/room-light-kiosk-log.txt"), found.text() + "\n");
        k.awaitLog("window open: ", 0, 60);
        k.process.destroy();   // SIGTERM
        assertThat(k.process.waitFor(10, TimeUnit.SECONDS)).isTrue();
        assertThat(k.process.exitValue()).as("exit code").isZero();
    }

    @Test void aRigsKioskLightsThePaintingWithTheLampsOfEveryCamera() throws Exception {
        Assumptions.assumeTrue(Canvases.displayAvailable(), "the kiosk needs an X display (run under xvfb-run)");
        // the arc replay's centre (0) and left (1) cameras: the centre one sees two lamps, the left one another two,
        // one of them the same, and its own is the strongest
        String text = Files.readString(RigRoomScene.RIG).replace("cameras.count=3", "cameras.count=2");
        Path rigFile = Files.writeString(dir.resolve("rig.properties"),
                String.join("\n", text.lines().filter(l -> !l.startsWith("cameras.2.")).toList()) + "\n");
        CameraRig rig = RigRoomScene.rig();
        List<Path> replays = new java.util.ArrayList<>();
        for (int c = 0; c < 2; c++) {
            Path to = Files.createDirectories(room.resolve("cam" + c));
            Mat frame = RigRoomScene.frame(rig, c, 17 + c);
            for (int i = 0; i < 6; i++) Imgcodecs.imwrite(to.resolve(String.format(Locale.ROOT, "%04d.png", i)).toString(), frame);
            frame.release();
            replays.add(to);
        }
        k = KioskProcess.startFused(dir, rigFile, replays, List.of("--room-light", "on"));
        // the first camera alone says 2 lamps, the strongest its green one in front (the release before)
        KioskProcess.LogLine found = k.awaitLog("room light: ", 0, 120);
        Files.writeString(Path.of("target/room-light-rig-kiosk-log.txt"), found.text() + "\n");
        assertThat(found.text()).contains("room light: 3 lamps, the strongest from the painting's left and above").contains("linear colour 1.00, 0.6");
        k.process.destroy();   // SIGTERM
        assertThat(k.process.waitFor(20, TimeUnit.SECONDS)).isTrue();
        assertThat(k.process.exitValue()).as("exit code").isZero();
    }
}
