package org.treps.track.roomlight;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.treps.cli.Cli;
import org.treps.model.RoomLight;

/** {@code treps track --room-light-csv} through the real command line on the Blender room. */
class RoomLightCsvTest {
    /** This test's replay through {@code track --room-light-csv} as the release before several cameras' CSV wrote it. */
    static final Path BEFORE_RIGS = RoomScene.DIR.resolve("track_room_light.csv");
    @TempDir Path tmp;
    private String err = "";

    private int treps(String... args) {
        Cli run = Cli.run(args);
        err = run.err();
        return run.code();
    }

    /** Six frames with all lamps on, then six with the warm one off; the camera of the renders in a settings file. */
    private Path replay() throws Exception {
        Path dir = Files.createDirectories(tmp.resolve("room"));
        for (int i = 0; i < 12; i++)
            Files.copy(RoomScene.DIR.resolve((i < 6 ? "all_on_" + i % 3 : "warm_off_" + i % 2) + ".png"), dir.resolve(String.format(Locale.ROOT, "%04d.png", i)));
        Files.writeString(tmp.resolve("camera.properties"), "camera.fovDegrees = 60\nscreen.cameraXM = 0\nscreen.cameraYM = 0\nscreen.cameraZM = 0.01\n");
        return dir;
    }

    @Test void writesTheEstimatePerFrame() throws Exception {
        Path room = replay(), out = tmp.resolve("out/light.csv"), rows = tmp.resolve("out/rows.csv");
        int code = treps("track", "--replay", room.toString(), "--fps", "10", "--settings", tmp.resolve("camera.properties").toString(),
                "--csv", rows.toString(), "--room-light-csv", out.toString());
        assertThat(code).as(err).isZero();
        List<String> lines = Files.readAllLines(out);
        assertThat(lines.get(0)).isEqualTo(RoomLightCsv.HEADER);
        assertThat(lines).hasSize(13);
        assertThat(Files.readAllLines(rows)).as("the tracking rows too").hasSize(13);
        RoomScene.Lamp warm = RoomScene.lamp("warm");
        for (int i = 1; i < lines.size(); i++) {
            String[] f = lines.get(i).split(",", -1);
            assertThat(f).hasSize(1 + 7 * RoomLight.MAX_LAMPS + 3);
            assertThat(f[0]).isEqualTo(Integer.toString(i - 1));
            assertThat(Double.parseDouble(f[f.length - 2])).as("ambient green").isPositive();
            if (i > 6) continue;
            RoomLight.Lamp first = new RoomLight.Lamp(d(f[1]), d(f[2]), d(f[3]), d(f[4]), d(f[5]), d(f[6]), d(f[7]));
            assertThat(warm.degreesTo(first)).as("row " + i + ": the warm lamp first").isLessThan(5);
            assertThat(warm.chromaticityErrorOf(first)).isLessThan(0.01);
            assertThat(f[22]).as("three lamps: the fourth slot is empty").isEmpty();
        }
        assertThat(Files.list(out.getParent())).containsExactlyInAnyOrder(out, rows);   // no temporary left behind
        // one camera writes what it wrote before rigs had a room-light CSV of their own (the file: that release's output)
        assertThat(Files.readAllBytes(out)).as("the same bytes as " + BEFORE_RIGS).isEqualTo(Files.readAllBytes(BEFORE_RIGS));
    }

    @Test void neverWritesOntoAnInput() throws Exception {
        Path room = replay(), frame = room.resolve("0000.png");
        byte[] before = Files.readAllBytes(frame);
        assertThat(treps("track", "--replay", room.toString(), "--settings", tmp.resolve("camera.properties").toString(),
                "--room-light-csv", frame.toString())).isEqualTo(3);
        assertThat(err.strip()).contains("0000.png").contains("refusing to overwrite an input").doesNotContain("\n");
        assertThat(Files.readAllBytes(frame)).isEqualTo(before);
        Path same = tmp.resolve("same.csv");
        assertThat(treps("track", "--replay", room.toString(), "--settings", tmp.resolve("camera.properties").toString(),
                "--csv", same.toString(), "--room-light-csv", same.toString())).isEqualTo(3);
        assertThat(err.strip()).contains("is also the --csv file").doesNotContain("\n");
        assertThat(same).doesNotExist();
    }

    private static double d(String s) { return Double.parseDouble(s); }
}
