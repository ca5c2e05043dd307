package org.treps.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@code treps rti} from the command line: what it writes, what it prints, how it refuses. */
class RtiCommandTest {
    private static final String SAMPLE = "samples/chelsea-strokes";

    @TempDir Path dir;

    @Test void writesAPtmNamedAfterThePaintingAndPrintsThePsnr() {
        Path out = dir.resolve("new/folder");
        Cli r = Cli.run("rti", SAMPLE, "--out", out.toString(), "--lights", "12");
        assertThat(r.code()).as(r.toString()).isEqualTo(Main.OK);
        assertThat(out.resolve("chelsea-strokes.ptm")).isRegularFile();
        assertThat(r.out()).contains("wrote ").containsPattern("held-out light .*: PSNR \\d+\\.\\d dB");
    }

    @Test void writesARelightFolder() {
        Cli r = Cli.run("rti", SAMPLE, "--out", dir.toString(), "--format", "relight", "--type", "hsh", "--lights", "16");
        assertThat(r.code()).as(r.toString()).isEqualTo(Main.OK);
        assertThat(dir.resolve("info.json")).isRegularFile();
        for (int j = 0; j < 9; j++) assertThat(dir.resolve("plane_" + j + ".jpg")).isRegularFile();
    }

    @Test void usageErrorsExitTwo() {
        Cli few = Cli.run("rti", SAMPLE, "--out", dir.toString(), "--lights", "5");
        assertThat(few.code()).isEqualTo(Main.USAGE);
        assertThat(few.err()).contains("--lights 5: need at least 6");
        Cli hshInPtm = Cli.run("rti", SAMPLE, "--out", dir.toString(), "--type", "hsh");
        assertThat(hshInPtm.code()).isEqualTo(Main.USAGE);
        assertThat(hshInPtm.err()).contains("--format relight");
    }

    @Test void badValuesExitThreeWithOneLine() throws Exception {
        Cli format = Cli.run("rti", SAMPLE, "--out", dir.toString(), "--format", "tiff");
        assertThat(format.code()).isEqualTo(Main.BAD_INPUT);
        assertThat(format.errLines()).containsExactly("treps: --format 'tiff': use ptm or relight");
        Path file = Files.writeString(dir.resolve("taken.txt"), "keep");
        Cli notAFolder = Cli.run("rti", SAMPLE, "--out", file.toString());
        assertThat(notAFolder.code()).isEqualTo(Main.BAD_INPUT);
        assertThat(notAFolder.errLines()).hasSize(1);
        assertThat(Files.readString(file)).isEqualTo("keep");
    }
}
