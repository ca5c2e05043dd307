package org.treps.render;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.treps.cli.Main;
import org.treps.io.ImageFiles;
import org.treps.io.maps.NormalMapFiles;
import org.treps.model.NormalMap;
import org.treps.model.RgbaImage;
import org.treps.model.YAxis;
import org.treps.render.reference.ReferenceRenderer;

/** A 16-bit normal map written by io.maps goes through {@code treps render} like an 8-bit one: the GPU image matches the CPU reference. */
class SixteenBitNormalRenderTest {
    @TempDir Path dir;

    @Test void render_reads_a_16_bit_normal_map() {
        RgbaImage colour = TestSurfaces.painting(48, 32, 5);
        NormalMap normals = TestSurfaces.bumpy(48, 32, 6);
        Path c = dir.resolve("colour.png"), n = dir.resolve("normal16.png"), out = dir.resolve("lit.png");
        ImageFiles.writePng(colour, c);
        NormalMapFiles.write(normals, n, YAxis.UP, 16);
        assertThat(Main.run("render", "--colour", c.toString(), "--normal", n.toString(), "--shader", "phong",
                "--light", "0.2,0.3,0.5", "--out", out.toString())).isEqualTo(Main.OK);
        Lighting l = Lighting.defaults().withLights(java.util.List.of(new Light(0.2, 0.3, 0.5, 1, 1, 1)));
        RgbaImage expected = ReferenceRenderer.render(colour, NormalMapFiles.read(n, 48, 32, YAxis.UP), Shading.PHONG, l);
        assertThat(OffscreenRendererTest.TOLERANCE.compare("cli-render-16", expected, ImageFiles.read(out))).isNull();
    }
}
