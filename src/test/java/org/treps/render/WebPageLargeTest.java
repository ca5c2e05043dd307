package org.treps.render;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import java.util.List;
import java.util.Map;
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
 * A large square painting (4096 x 4096, the normals of a cheap procedural relief; the horizons' tiles are
 * WebPageTilesTest's) opens progressively: the first frame draws from
 * the 512 overview before any tile script arrives; the whole canvas in a 512-pixel view needs no tile at all; a
 * closer zoom fetches the one tile of the level at factor 2; one pixel a texel across a corner of four tiles
 * fetches those four of the full level's nine and no other, and matches the CPU reference of the whole canvas; with
 * a budget of four tiles the level-2 tile is then given back. The
 * true 16k x 16k case was run by hand (docs/performance.md, Web page): the same code, more tiles.
 */
class WebPageLargeTest {
    static final int S = 4096, VIEW = 512;
    static final double DEPTH = 6;

    @TempDir static Path dir;
    static RgbaImage colour;
    static HeightMap heights;
    static NormalMap normals;
    static Path page;

    /** Brush-stroke-like ridges and a slow colour wash: smooth, so the maps deflate and the export stays quick. */
    static HeightMap strokes(int w, int h) {
        HeightMap m = new HeightMap(w, h);
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++)
                m.set(x, y, (float) (0.5 + 0.3 * Math.sin(2 * Math.PI * (x + 0.4 * y) / 61.0) * Math.sin(2 * Math.PI * y / 173.0)
                        + 0.2 * Math.sin(2 * Math.PI * (x - y) / 389.0)));
        return m;
    }

    static RgbaImage wash(int w, int h) {
        int[] px = new int[w * h];
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++) {
                int r = (int) (130 + 90 * Math.sin(x / 301.0)), g = (int) (120 + 80 * Math.cos(y / 257.0)), b = (int) (110 + 60 * Math.sin((x + y) / 419.0));
                px[y * w + x] = 0xff000000 | r << 16 | g << 8 | b;
            }
        return new RgbaImage(w, h, px);
    }

    @BeforeAll static void export() throws Exception {
        Chromium.assumeAvailable();
        colour = wash(S, S);
        heights = strokes(S, S);
        normals = ReliefScenes.normals(heights, DEPTH);
        page = dir.resolve("large");
        WebExport.write(page, new WebScene("large", colour, normals, null, Shading.BLINN_PHONG, Lighting.defaults(), Relief.NONE));
    }

    @SuppressWarnings("unchecked")
    private static List<Object> loaded(Chromium.Page p, int step) {
        return (List<Object>) ((Map<String, Object>) p.result(step).get("value")).get("loaded");
    }

    @Test void itOpensFromTheOverviewAndFetchesOnlyTheTilesInViewAtTheLevelTheZoomNeeds() throws Exception {
        // the full level's cuts are at 1365 and 2731: a view centred on (2731, 2731) at one pixel a texel shows the
        // corner of four tiles; pan is the view centre's offset from the canvas centre in canvas units
        double corner = 2731.0 / S - 0.5;
        String light = "light=0.7,0.6,0.3";
        // a budget of four tiles (?tiles=4): the corner's four push out the level-2 tile drawn before them
        Chromium.Page p = Chromium.open(page.resolve("index.html").toUri() + "?tiles=4", VIEW, VIEW, List.of(
                Chromium.step("evaluate", "expression", "({first: document.getElementById('treps').dataset.firstLevel,"
                        + " scripts: document.getElementById('treps').dataset.firstFrameTileScripts})"),
                Chromium.step("evaluate", "expression", "window.treps.tiles()"),
                Chromium.step("hash", "hash", light + "&zoom=2.5"),
                Chromium.step("evaluate", "expression", "window.treps.tiles()"),
                Chromium.step("hash", "hash", light + "&zoom=8&pan=" + corner + "," + corner),
                Chromium.step("pixels"),
                Chromium.step("evaluate", "expression", "window.treps.tiles()")), List.of(), dir);
        assertThat(p.errors()).isEmpty();
        assertThat(p.result(0).get("value")).as("the first frame").isEqualTo(Map.of("first", "preview", "scripts", "0"));
        assertThat(loaded(p, 1)).as("the whole canvas in 512 pixels: the 512 overview is enough").isEmpty();
        assertThat(loaded(p, 3)).as("zoom 2.5: the level at factor 2, one tile").containsExactly("f2-0-0");
        assertThat(loaded(p, 6).subList(1, loaded(p, 6).size())).as("one pixel a texel at the corner: four of the nine full tiles")
                .containsExactlyInAnyOrder("f1-1-1", "f1-1-2", "f1-2-1", "f1-2-2");
        @SuppressWarnings("unchecked") List<Object> resident = (List<Object>) ((Map<String, Object>) p.result(6).get("value")).get("resident");
        assertThat(resident).as("the tiles with textures, within the budget of 4").containsExactlyInAnyOrder("f1-1-1", "f1-1-2", "f1-2-1", "f1-2-2");
        RgbaImage whole = ReferenceRenderer.render(colour, normals, Shading.BLINN_PHONG,
                Lighting.defaults().withLight(Light.white(0.7, 0.6, 0.3)));
        int x0 = 2731 - VIEW / 2, y0 = 2731 - VIEW / 2;
        int[] px = new int[VIEW * VIEW];
        for (int y = 0; y < VIEW; y++) System.arraycopy(whole.pixels(), (y0 + y) * S + x0, px, y * VIEW, VIEW);
        ReliefRenderingTest.assertClose("web-large-corner", new RgbaImage(VIEW, VIEW, px), p.image(5));
    }
}
