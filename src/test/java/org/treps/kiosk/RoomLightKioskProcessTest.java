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
import org.treps.render.viewer.Canvases;

/**
 * A real {@code treps kiosk SAMPLE --replay ROOM --loop --locked --room-light on} process on the Blender room
 * (src/test/resources/roomlight): its log says it found the three lamps, the strongest from the painting's right
 * and above, and SIGTERM still ends it with exit 0.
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
}
