package org.treps.track.roomlight;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.TreeMap;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.opencv.core.Mat;
import org.opencv.imgcodecs.Imgcodecs;
import org.treps.cli.Cli;
import org.treps.model.CameraRig;
import org.treps.model.RoomLight;

/**
 * {@code treps track --replay A --replay B --replay C --room-light-csv FILE} through the real command line: the three
 * cameras of src/test/resources/track/multicam_arc (rig.properties) each filming {@link RigRoomScene}'s five lamps,
 * eight frames a camera with fresh sensor noise in each. The CSV holds the lamps of all three cameras, the one two of
 * them see once and triangulated.
 */
class RigRoomLightCsvTest {
    static final int FRAMES = 8;
    /** The tolerance of the lamps one camera sees (RigRoomLightTest), and of the triangulated one. */
    static final double DEGREES = 5, TRIANGULATED_DEGREES = 1;
    @TempDir Path tmp;
    private String err = "";

    private int treps(String... args) {
        Cli run = Cli.run(args);
        err = run.err();
        return run.code();
    }

    private List<String> replays(int frames) {
        CameraRig rig = RigRoomScene.rig();
        List<String> args = new ArrayList<>();
        for (int c = 0; c < rig.size(); c++) {
            Path dir = tmp.resolve("cam" + c);
            try {
                Files.createDirectories(dir);
                for (int i = 0; i < frames; i++) {
                    Mat frame = RigRoomScene.frame(rig, c, 1000L * c + i);
                    Imgcodecs.imwrite(dir.resolve(String.format(Locale.ROOT, "%04d.png", i)).toString(), frame);
                    frame.release();
                }
            } catch (java.io.IOException e) {
                throw new java.io.UncheckedIOException(e);
            }
            args.add("--replay");
            args.add(dir.toString());
        }
        return args;
    }

    @Test void writesTheRigsMergedLightPerFusedFrameWithTheSharedLampOnceAndTriangulated() throws Exception {
        Path out = tmp.resolve("out/light.csv"), rows = tmp.resolve("out/rows.csv");
        List<String> args = new ArrayList<>(List.of("track", "--fps", "10", "--settings", RigRoomScene.RIG.toString(), "--csv", rows.toString(),
                "--room-light-csv", out.toString()));
        args.addAll(replays(FRAMES));
        assertThat(treps(args.toArray(String[]::new))).as(err).isZero();
        Files.createDirectories(Path.of("target"));
        Files.copy(out, Path.of("target/rig-room-light.csv"), java.nio.file.StandardCopyOption.REPLACE_EXISTING);   // to look at
        List<String> lines = Files.readAllLines(out);
        assertThat(lines.get(0)).isEqualTo(RoomLightCsv.RIG_HEADER).startsWith(RoomLightCsv.HEADER + ",");
        assertThat(lines).as("a header and a row per fused frame").hasSize(FRAMES + 1);
        assertThat(Files.readAllLines(rows)).as("the fused tracking rows too").hasSize(FRAMES + 1);
        List<String> header = Arrays.asList(lines.get(0).split(","));
        for (int i = 1; i < lines.size(); i++) {
            String[] f = lines.get(i).split(",", -1);
            assertThat(f).hasSize(header.size());
            assertThat(f[0]).isEqualTo(Integer.toString(i - 1));
            Map<String, Integer> slot = new TreeMap<>();
            for (RigRoomScene.Lamp truth : List.of(RigRoomScene.LEFT, RigRoomScene.SHARED, RigRoomScene.CENTRE, RigRoomScene.RIGHT)) {
                int k = nearestSlot(f, truth);
                assertThat(k).as("row %d: %s found", i, truth.name()).isPositive();
                slot.put(truth.name(), k);
                double off = truth.degreesTo(lamp(f, k));
                assertThat(off).as("row %d: %s, degrees off", i, truth.name())
                        .isLessThan(truth == RigRoomScene.SHARED ? TRIANGULATED_DEGREES : DEGREES);
            }
            assertThat(slot.values()).as("row %d: four lamps in four slots, the faint fifth left out", i)
                    .doesNotHaveDuplicates().hasSize(4);
            int shared = slot.get("shared");
            for (int k = 1; k <= RoomLight.MAX_LAMPS; k++)
                if (k != shared)
                    assertThat(RigRoomScene.SHARED.degreesTo(lamp(f, k))).as("row %d: the shared lamp counted once", i)
                            .isGreaterThan(2 * RoomLightMerge.SAME_LAMP_DEGREES);
            assertThat(cell(f, header, "light" + shared + "_cameras")).as("row %d: who saw the shared lamp", i).isEqualTo("0 1");
            double distance = Double.parseDouble(cell(f, header, "light" + shared + "_distance_m"));
            RigRoomScene.Lamp s = RigRoomScene.SHARED;
            double truthDistance = Math.sqrt(s.x() * s.x() + s.y() * s.y() + s.z() * s.z());
            assertThat(distance / truthDistance).as("row %d: the shared lamp's distance over the truth", i).isBetween(0.95, 1.05);
            for (String[] own : new String[][] {{"left", "1"}, {"centre", "0"}, {"right", "2"}}) {
                assertThat(cell(f, header, "light" + slot.get(own[0]) + "_cameras")).as("row %d: who saw the %s lamp", i, own[0]).isEqualTo(own[1]);
                assertThat(cell(f, header, "light" + slot.get(own[0]) + "_distance_m")).as("one camera: no distance").isEmpty();
            }
        }
        assertThat(Files.list(out.getParent())).containsExactlyInAnyOrder(out, rows);   // no temporary left behind
    }

    @Test void refusesToWriteOntoAnInputOrTheOtherOutput() throws Exception {
        List<String> replays = replays(1);
        Path frame = tmp.resolve("cam1/0000.png");
        byte[] before = Files.readAllBytes(frame);
        List<String> args = new ArrayList<>(List.of("track", "--settings", RigRoomScene.RIG.toString(), "--room-light-csv", frame.toString()));
        args.addAll(replays);
        assertThat(treps(args.toArray(String[]::new))).isEqualTo(3);
        assertThat(err.strip()).contains("0000.png").contains("refusing to overwrite an input").doesNotContain("\n");
        assertThat(Files.readAllBytes(frame)).isEqualTo(before);
        Path same = tmp.resolve("same.csv");
        args = new ArrayList<>(List.of("track", "--settings", RigRoomScene.RIG.toString(), "--csv", same.toString(),
                "--room-light-csv", same.toString()));
        args.addAll(replays);
        assertThat(treps(args.toArray(String[]::new))).isEqualTo(3);
        assertThat(err.strip()).contains("is also the --csv file").doesNotContain("\n");
        assertThat(same).doesNotExist();
    }

    /** The slot (1..4) whose lamp is nearest to {@code truth}, or 0 when none is within {@link #DEGREES}. */
    private static int nearestSlot(String[] f, RigRoomScene.Lamp truth) {
        int best = 0;
        double bestAngle = DEGREES;
        for (int k = 1; k <= RoomLight.MAX_LAMPS; k++) {
            if (f[7 * (k - 1) + 1].isEmpty()) continue;
            double a = truth.degreesTo(lamp(f, k));
            if (a < bestAngle) {
                best = k;
                bestAngle = a;
            }
        }
        return best;
    }

    private static RoomLight.Lamp lamp(String[] f, int slot) {
        int o = 7 * (slot - 1) + 1;
        double[] v = new double[7];
        for (int i = 0; i < 7; i++) v[i] = Double.parseDouble(f[o + i]);
        return new RoomLight.Lamp(v[0], v[1], v[2], v[3], v[4], v[5], v[6]);
    }

    private static String cell(String[] f, List<String> header, String column) {
        int i = header.indexOf(column);
        assertThat(i).as("column " + column).isNotNegative();
        return f[i];
    }
}
