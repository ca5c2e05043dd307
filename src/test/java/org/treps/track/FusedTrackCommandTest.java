package org.treps.track;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.treps.cli.Cli;

/** {@code treps track} with several replays, through the real command line: the fused CSV, and refusals. */
class FusedTrackCommandTest {
    @TempDir Path tmp;
    private String err = "";

    private int treps(String... args) {
        Cli run = Cli.run(args);
        err = run.err();
        return run.code();
    }

    @Test void twoReplaysFuseIntoEyesInMetres() throws Exception {
        MulticamReplay r = new MulticamReplay();
        // the rig of the centre and right cameras, with the first 60 frames of each (a copy, so the run stays short)
        Path rig = Files.writeString(tmp.resolve("rig.properties"), Files.readString(r.folder.resolve("rig.properties"))
                .replace("cameras.count=3", "cameras.count=2").replace("cameras.1.", "cameras.x.").replace("cameras.2.", "cameras.1."));
        Files.writeString(rig, Files.readString(rig).lines().filter(l -> !l.startsWith("cameras.x.")).reduce("", (a, b) -> a + b + "\n"));
        Path a = copy(r.folder.resolve("cam0"), tmp.resolve("a"), 130, 150), b = copy(r.folder.resolve("cam2"), tmp.resolve("b"), 130, 150);
        Path csv = tmp.resolve("out/fused.csv");
        int code = treps("track", "--replay", a.toString(), "--replay", b.toString(), "--settings", rig.toString(), "--csv", csv.toString());
        assertThat(code).as(err).isZero();
        List<String> lines = Files.readAllLines(csv);
        assertThat(lines.get(0)).isEqualTo(FusedCsv.HEADER).contains("eye_x_m,eye_y_m,eye_z_m,cameras");
        assertThat(lines).hasSize(21);
        long both = lines.stream().skip(1).filter(l -> l.split(",", -1)[6].equals("0 1")).count();
        assertThat(both).as("rows seen by both cameras").isGreaterThan(5);
        int firstBoth = -1;
        for (String l : lines.subList(1, lines.size())) {
            String[] f = l.split(",", -1);
            int frame = 130 + Integer.parseInt(f[0]);
            if (!f[6].equals("0 1")) continue;
            assertThat(f[7]).isEqualTo("1");
            assertThat(Double.parseDouble(f[8])).as("residual").isLessThan(0.05);
            if (firstBoth < 0) firstBoth = frame;
            // the first frames seen by both still blend away the one camera's step from before
            if (frame < firstBoth + 5) continue;
            WindowEye.Vec eye = new WindowEye.Vec(Double.parseDouble(f[3]), Double.parseDouble(f[4]), Double.parseDouble(f[5]));
            assertThat(eye.distance(r.truth.get(frame).eye())).as(l).isLessThan(0.05);
        }
    }

    @Test void replaysOfDifferentLengthsAreRefused() throws Exception {
        MulticamReplay r = new MulticamReplay();
        Path a = copy(r.folder.resolve("cam0"), tmp.resolve("a"), 0, 10), b = copy(r.folder.resolve("cam1"), tmp.resolve("b"), 0, 9);
        Path rig = Files.writeString(tmp.resolve("rig.properties"), "cameras.count=2\ncameras.1.xM=-0.45\ncameras.1.yawDegrees=-40\n");
        assertThat(treps("track", "--replay", a.toString(), "--replay", b.toString(), "--settings", rig.toString())).isEqualTo(3);
        assertThat(err.strip()).doesNotContain("\n").contains("has 9 frames but").contains(b.toString());
    }

    @Test void replaysOfDifferentRatesAreRefused() throws Exception {
        MulticamReplay r = new MulticamReplay();
        Path a = copy(r.folder.resolve("cam0"), tmp.resolve("a"), 0, 3), b = copy(r.folder.resolve("cam1"), tmp.resolve("b"), 0, 3);
        Files.writeString(b.resolve("timestamps.csv"), "frame,seconds\n0,0.0\n1,0.1\n2,0.2\n");
        Path rig = Files.writeString(tmp.resolve("rig.properties"), "cameras.count=2\ncameras.1.xM=-0.45\ncameras.1.yawDegrees=-40\n");
        assertThat(treps("track", "--replay", a.toString(), "--replay", b.toString(), "--settings", rig.toString())).isEqualTo(3);
        assertThat(err.strip()).doesNotContain("\n").contains("fps");
    }

    @Test void moreReplaysThanCamerasAreRefused() throws Exception {
        MulticamReplay r = new MulticamReplay();
        Path none = tmp.resolve("none.properties");
        assertThat(treps("track", "--replay", r.folder.resolve("cam0").toString(), "--replay", r.folder.resolve("cam1").toString(),
                "--settings", none.toString())).isEqualTo(3);
        assertThat(err.strip()).doesNotContain("\n").contains("describes 1 camera").contains("2 --replay");
    }

    @Test void aRigWithTheSamePoseTwiceIsRefused() throws Exception {
        MulticamReplay r = new MulticamReplay();
        Path rig = Files.writeString(tmp.resolve("rig.properties"), "cameras.count=2\ncameras.1.yM=0.165\ncameras.1.zM=0.02\n");
        assertThat(treps("track", "--replay", r.folder.resolve("cam0").toString(), "--replay", r.folder.resolve("cam1").toString(),
                "--settings", rig.toString())).isEqualTo(3);
        assertThat(err.strip()).doesNotContain("\n").contains("same pose");
    }

    @Test void missingCamerasGiveOneLine() throws Exception {
        Path rig = Files.writeString(tmp.resolve("rig.properties"), "cameras.count=2\ncameras.1.xM=-0.45\ncameras.1.yawDegrees=-40\n");
        assertThat(treps("track", "--camera", "37", "--camera", "38", "--settings", rig.toString(), "--seconds", "1")).isEqualTo(3);
        assertThat(err.lines().filter(l -> !l.contains("WARN")).toList()).hasSize(1).allMatch(l -> l.contains("37"));
        assertThat(treps("track", "--camera", "37", "--camera", "37", "--settings", rig.toString())).isEqualTo(3);
        assertThat(err.strip()).doesNotContain("\n").contains("twice");
    }

    /** Frames from..to-1 of a replay folder, renumbered from 0. */
    private static Path copy(Path from, Path to, int first, int end) throws Exception {
        Files.createDirectories(to);
        for (int i = first; i < end; i++)
            Files.copy(from.resolve(String.format("%04d.jpg", i)), to.resolve(String.format("%04d.jpg", i - first)));
        return to;
    }
}
