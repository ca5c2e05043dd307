package org.treps.render;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.treps.model.HeightMap;
import org.treps.model.NormalMap;
import org.treps.model.RgbaImage;
import org.treps.render.reference.ReferenceRenderer;
import org.treps.web.Chromium;
import org.treps.web.WebExport;
import org.treps.web.WebScene;

/** A page exported in linear light (a capture's) compiles LINEAR_LIGHT and matches the CPU reference in Chromium. */
class WebPageLinearLightTest {
    static final int W = 96, H = 72, DEPTH = 8;
    @TempDir static Path dir;

    @Test void aLinearLightPageMatchesTheReferenceAndNotTheStoredColourLit() throws Exception {
        Chromium.assumeAvailable();
        RgbaImage colour = TestSurfaces.painting(W, H, 5);
        HeightMap heights = ReliefScenes.blobs(W, H, 6);
        NormalMap normals = ReliefScenes.normals(heights, DEPTH);
        Lighting linear = WebPageReliefTest.FAR.withLinearLight(true);
        Path page = dir.resolve("linear");
        WebExport.write(page, new WebScene("linear", colour, normals, ReliefMaps.bake(heights, DEPTH), Shading.PHONG, linear, Relief.DEFAULT));
        Chromium.Page p = Chromium.open(page.resolve("index.html").toUri().toString(), W, H, List.of(Chromium.step("pixels")), List.of(), dir);
        assertThat(p.errors()).as("console errors").isEmpty();
        RgbaImage expected = ReferenceRenderer.render(colour, normals, heights, DEPTH, Relief.DEFAULT, Shading.PHONG, linear);
        ReliefRenderingTest.assertClose("web-linear-light", expected, p.image(0));
        RgbaImage stored = ReferenceRenderer.render(colour, normals, heights, DEPTH, Relief.DEFAULT, Shading.PHONG, linear.withLinearLight(false));
        assertThat(meanDifference(expected, stored)).as("the switch changes this frame")
                .isGreaterThan(2 * ReliefRenderingTest.MEAN_TOLERANCE);
    }

    private static double meanDifference(RgbaImage a, RgbaImage b) {
        double sum = 0;
        for (int i = 0; i < a.pixels().length; i++)
            for (int shift = 0; shift <= 16; shift += 8) sum += Math.abs((a.pixels()[i] >> shift & 0xff) - (b.pixels()[i] >> shift & 0xff)) / 3.0;
        return sum / a.pixels().length;
    }
}
