package org.treps.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.treps.io.ImageFiles;
import org.treps.io.chain.ChainFiles;
import org.treps.io.chain.ChainPresets;
import org.treps.model.RgbaImage;

/** {@code --chain} on render (view and kiosk share the same option definition, SurfaceOptions). */
class ChainOptionTest {
    @TempDir Path dir;
    private Path painting;
    private final PrintStream savedErr = System.err;
    private final java.io.ByteArrayOutputStream err = new java.io.ByteArrayOutputStream();

    @BeforeEach void painting() {
        System.setErr(new PrintStream(err, true, java.nio.charset.StandardCharsets.UTF_8));
        int w = 48, h = 32;
        int[] px = new int[w * h];
        java.util.Random random = new java.util.Random(5);
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++) {
                int v = (x / 6 + y / 5) % 2 == 0 ? 60 : 200;
                v += random.nextInt(30);
                px[y * w + x] = 0xff000000 | v << 16 | (255 - v) << 8 | 128;
            }
        painting = dir.resolve("p.png");
        ImageFiles.writePng(new RgbaImage(w, h, px), painting);
    }

    @AfterEach void restore() { System.setErr(savedErr); }

    /** The bundled sample: real strokes, so the stroke filters of a chain matter. */
    private static final Path SAMPLE = Path.of("samples/chelsea-strokes");

    private RgbaImage render(String... chain) {
        Path out = dir.resolve("out-" + String.join("", chain).replaceAll("\\W", "") + ".png");
        String[] args = {"render", SAMPLE.toString(), "--size", "80x60", "--light", "0.1,0.2,0.3", "--bump", "2", "--out", out.toString()};
        String[] all = java.util.Arrays.copyOf(args, args.length + chain.length);
        System.arraycopy(chain, 0, all, args.length, chain.length);
        assertThat(Main.run(all)).as(err.toString()).isEqualTo(Main.OK);
        return ImageFiles.read(out);
    }

    @Test void theChainChoosesHowThePaintingIsBuilt() {
        RgbaImage byDefault = render(), standard = render("--chain", "standard"), simple = render("--chain", "simple");
        assertThat(standard).isEqualTo(byDefault);
        assertThat(simple).isNotEqualTo(standard);
        Path file = dir.resolve("simple.xml");
        ChainFiles.write(ChainPresets.load("simple"), file);
        assertThat(render("--chain", file.toString())).isEqualTo(simple);
    }

    @Test void aChainNeedsAPaintingAndMustExist() throws Exception {
        Path n = dir.resolve("n.png");
        org.treps.io.maps.NormalMapFiles.write(org.treps.model.NormalMap.flat(48, 32), n, org.treps.model.YAxis.UP);
        assertThat(Main.run("render", "--colour", painting.toString(), "--normal", n.toString(), "--chain", "fast",
                "--out", dir.resolve("x.png").toString())).isEqualTo(Main.USAGE);
        assertThat(Main.run("render", painting.toString(), "--chain", "fancy", "--out", dir.resolve("y.png").toString())).isEqualTo(Main.BAD_INPUT);
        assertThat(err.toString()).contains("fancy: no such chain file, and not a preset (standard, simple, fast, complex)");
        assertThat(Files.exists(dir.resolve("x.png")) || Files.exists(dir.resolve("y.png"))).isFalse();
    }
}
