package org.treps.track;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.data.Offset.offset;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.treps.cli.Cli;
import org.treps.cli.Main;

/** {@code treps track} and {@code treps record} through the real command line. */
class TrackCommandTest {
    @TempDir Path tmp;
    private String err = "";

    private int treps(String... args) {
        Cli run = Cli.run(args);
        err = run.err();
        return run.code();
    }

    private String noSettings() { return tmp.resolve("no-settings.properties").toString(); }

    @Test
    void writesOneRowPerFrameWithTheEyeNearTheTruth() throws Exception {
        Replay replay = new Replay("still");
        Path csv = tmp.resolve("out/still.csv");
        int code = treps("track", "--replay", replay.folder.toString(), "--detector", "haar-alt2", "--csv", csv.toString(),
                "--settings", noSettings(), "--eye", "0.5,0.4");
        assertThat(code).as(err).isZero();
        List<String> lines = Files.readAllLines(csv);
        assertThat(lines.get(0)).isEqualTo(TrackingCsv.HEADER);
        assertThat(lines).hasSize(replay.truth.size() + 1);
        for (int i = 1; i < lines.size(); i++) {
            String[] f = lines.get(i).split(",", -1);
            assertThat(f).hasSize(15);
            assertThat(f[0]).isEqualTo(Integer.toString(i - 1));
            assertThat(Double.parseDouble(f[1])).isCloseTo((i - 1) / 30.0, offset(1e-4));
            assertThat(f[2]).isEqualTo("1");
            Replay.Truth t = replay.truth.get(i - 1);
            assertThat(Math.hypot(Double.parseDouble(f[7]) - t.eye().x(), Double.parseDouble(f[8]) - t.eye().y())).isLessThan(8);
            assertThat(Double.parseDouble(f[13])).isPositive();
        }
        assertThat(Files.list(csv.getParent())).containsExactly(csv); // no temporary left behind
    }

    @Test
    void mirrorGivesCoordinatesInTheMirroredFrame() throws Exception {
        Path folder = new Replay("moving").folder;
        Path plain = tmp.resolve("plain.csv"), mirrored = tmp.resolve("mirrored.csv");
        assertThat(treps("track", "--replay", folder.toString(), "--detector", "blazeface", "--csv", plain.toString(), "--settings", noSettings())).isZero();
        assertThat(treps("track", "--replay", folder.toString(), "--detector", "blazeface", "--csv", mirrored.toString(), "--settings", noSettings(), "--mirror")).isZero();
        List<String> a = Files.readAllLines(plain), b = Files.readAllLines(mirrored);
        for (int i = 1; i < a.size(); i++) {
            String[] p = a.get(i).split(","), m = b.get(i).split(",");
            if (p[2].equals("0") || m[2].equals("0")) continue;
            assertThat(Double.parseDouble(m[7])).isCloseTo(320 - Double.parseDouble(p[7]), offset(3.0));
            assertThat(Double.parseDouble(m[8])).isCloseTo(Double.parseDouble(p[8]), offset(3.0));
            assertThat(Double.parseDouble(m[11])).isCloseTo(Double.parseDouble(p[11]), offset(0.03));
        }
    }

    @Test
    void sizeScalesLargerReplayFramesDown() throws Exception {
        Path csv = tmp.resolve("small.csv");
        assertThat(treps("track", "--replay", new Replay("still").folder.toString(), "--size", "160x120", "--detector", "blazeface",
                "--csv", csv.toString(), "--settings", noSettings())).as(err).isZero();
        String[] row = Files.readAllLines(csv).get(30).split(",");
        assertThat(Double.parseDouble(row[7])).isCloseTo(80, offset(4.0));
    }

    @Test
    void aMissingCameraIsOneClearLineAndExitCode3() {
        Path csv = tmp.resolve("cam.csv");
        assertThat(treps("track", "--camera", "97", "--csv", csv.toString(), "--settings", noSettings())).isEqualTo(Main.BAD_INPUT);
        assertThat(err).isEqualTo("treps: No camera found at index 97; head tracking is off, the mouse moves the light" + System.lineSeparator());
        assertThat(csv).doesNotExist();
        assertThat(treps("record", "--camera", "97", "--out", tmp.resolve("rec").toString())).isEqualTo(Main.BAD_INPUT);
        assertThat(err).startsWith("treps: No camera found at index 97");
    }

    @Test
    void badArgumentsAreOneLineEach() throws Exception {
        Path mp4 = Files.writeString(tmp.resolve("clip.mp4"), "x");
        assertThat(treps("track", "--replay", mp4.toString(), "--settings", noSettings())).isEqualTo(Main.BAD_INPUT);
        assertThat(err).contains("clip.mp4").contains("cannot read mp4").doesNotContain("Exception");
        assertThat(treps("track", "--replay", mp4.toString(), "--detector", "sonar", "--settings", noSettings())).isEqualTo(Main.BAD_INPUT);
        assertThat(err.trim()).isEqualTo("treps: --detector sonar is not one of haar, haar-alt2, profile, lbp, blazeface, blazeface-full, blazeface-tiled");
        assertThat(treps("track", "--replay", mp4.toString(), "--eye", "half", "--settings", noSettings())).isEqualTo(Main.BAD_INPUT);
        assertThat(err).contains("--eye half");
        assertThat(treps("track", "--replay", mp4.toString(), "--camera", "0")).isEqualTo(Main.USAGE);
    }
}
