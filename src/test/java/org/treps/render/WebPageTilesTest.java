package org.treps.render;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.treps.model.HeightMap;
import org.treps.model.NormalMap;
import org.treps.model.RgbaImage;
import org.treps.render.reference.ReferenceRenderer;
import org.treps.web.Chromium;
import org.treps.web.WebExport;
import org.treps.web.WebScene;

/**
 * A large canvas goes as an overview and levels of detail cut into tiles (web.WebPyramid), each lit in its own space
 * by the shared shaders: zoomed to one pixel per texel over a seam, the page fetches the two full-resolution tiles in
 * view and no other, and matches the CPU reference of the whole canvas, the seam's columns alone too (a seam would be
 * too thin for the whole window's tolerance). The painting is long and low (10000x48), so the test stays cheap, and
 * longer than 8192 texels, which once made the page upscale its overview to WebGL's limit.
 */
class WebPageTilesTest {
    static final int W = 10000, H = 48, VIEW = 1000;
    static final double DEPTH = 8;

    @TempDir static Path dir;
    static RgbaImage colour;
    static HeightMap heights;
    static NormalMap normals;
    static Path page;
    static WebExport.Report report;

    @BeforeAll static void export() throws Exception {
        Chromium.assumeAvailable();
        colour = TestSurfaces.painting(W, H, 11);
        heights = ReliefScenes.blobs(W, H, 7, 300);
        // a dome across the seam, so that the taps about its texels (varnish, parallax) reach into the other tile
        for (int y = 0; y < H; y++)
            for (int x = W / 2 - 24; x < W / 2 + 24; x++) {
                double r2 = (Math.pow(x + 0.5 - W / 2.0, 2) + Math.pow(y + 0.5 - H / 2.0, 2)) / (22.0 * 22.0);
                if (r2 < 1) heights.set(x, y, (float) Math.max(heights.get(x, y), 1 - r2));
            }
        normals = ReliefScenes.normals(heights, DEPTH);
        page = dir.resolve("long");
        report = WebExport.write(page, new WebScene("long", colour, normals, ReliefMaps.bake(heights, DEPTH), Shading.PHONG,
                Lighting.defaults(), Relief.DEFAULT));
    }

    private static RgbaImage crop(RgbaImage image, int x0, int x1) {
        int[] px = new int[(x1 - x0) * image.height()];
        for (int y = 0; y < image.height(); y++)
            System.arraycopy(image.pixels(), y * image.width() + x0, px, y * (x1 - x0), x1 - x0);
        return new RgbaImage(x1 - x0, image.height(), px);
    }

    @Test void aCanvasLongerThanATextureIsDrawnAsFullResolutionTilesThatMeetWithoutASeam() throws Exception {
        assertThat(report.tiles()).as("10000 texels cut in six, the middle seam at 5000").isEqualTo(6);
        assertThat(Files.readString(page.resolve("maps.js"))).contains("\"levels\"", "tiles/f1-0-5.js");
        // a light low over the seam, a little to its right: positions, distances and shadows all cross it; the varnish's
        // blur, the parallax march and the unsharp mask's taps reach across it
        String[] views = {"light=0.52,0.5,0.02", "light=0.52,0.5,0.02&varnish=0.6&eye=0.46,0.5,0.3",
                "light=0.52,0.5,0.02&mode=unsharp&unsharp-radius=8"};
        Lighting low = Lighting.defaults().withLight(Light.white(0.52, 0.5, 0.02));
        Lighting[] lightings = {low, low.withVarnish(new Varnish(0.6, Varnish.DEFAULT_ROUGHNESS, Varnish.DEFAULT_BLUR_TEXELS)),
                low.withMode(RenderMode.DEFAULT.withKind(RenderMode.Kind.UNSHARP).withUnsharp(RenderMode.DEFAULT.unsharpGain(), 8))};
        Relief[] reliefs = {Relief.DEFAULT, Relief.DEFAULT.withEye(new Relief.Eye(0.46, 0.5, 0.3)), Relief.DEFAULT};
        List<java.util.Map<String, Object>> steps = new java.util.ArrayList<>();
        for (String v : views) {
            // zoom 10: the 1000-pixel view shows 1000 texels, one pixel each, about the canvas centre (the seam, 5000)
            steps.add(Chromium.step("hash", "hash", v + "&zoom=10"));
            steps.add(Chromium.step("pixels"));
        }
        steps.add(Chromium.step("evaluate", "expression", "window.treps.tiles()"));
        Chromium.Page p = Chromium.open(page.resolve("index.html").toUri().toString(), VIEW, H, steps, List.of(), dir);
        assertThat(p.errors()).isEmpty();
        // the whole canvas in 1000 pixels wants the level at factor 8 (1250 texels, one tile; the 313-texel overview is
        // too coarse); one pixel a texel, the full level's two tiles either side of the seam, and none of the others
        @SuppressWarnings("unchecked") java.util.Map<String, Object> tiles = (java.util.Map<String, Object>) p.result(2 * views.length).get("value");
        List<Object> loaded = (List<Object>) tiles.get("loaded");
        assertThat(loaded).as("the tile scripts loaded").hasSize(3).first().isEqualTo("f8-0-0");
        // the two load at once, so either may arrive first
        assertThat(loaded.subList(1, 3)).as("the tile scripts the zoom loaded").containsExactlyInAnyOrder("f1-0-2", "f1-0-3");
        for (int i = 0; i < views.length; i++) {
            RgbaImage expected = crop(ReferenceRenderer.render(colour, normals, heights, DEPTH, reliefs[i], Shading.PHONG, lightings[i]),
                    W / 2 - VIEW / 2, W / 2 + VIEW / 2);
            RgbaImage frame = p.image(2 * i + 1);
            String name = "web-tiles-" + i;
            ReliefRenderingTest.assertClose(name, expected, frame);
            ReliefRenderingTest.assertClose(name + "-seam", crop(expected, VIEW / 2 - 12, VIEW / 2 + 12), crop(frame, VIEW / 2 - 12, VIEW / 2 + 12));
        }
    }
}
