package org.treps.render;

import static org.assertj.core.api.Assertions.assertThat;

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

/** The page's keys and wheel in Chromium, as the desktop viewer's: each changes the view (and its fragment) as it says. */
class WebPageControlsTest {
    static final int W = 96, H = 72;
    @TempDir static Path dir;
    static Path page;
    static RgbaImage colour;
    static HeightMap heights;
    static NormalMap normals;

    @BeforeAll static void export() throws Exception {
        Chromium.assumeAvailable();
        colour = TestSurfaces.painting(W, H, 5);
        heights = ReliefScenes.blobs(W, H, 6);
        normals = ReliefScenes.normals(heights, 8);
        page = dir.resolve("page");
        WebExport.write(page, new WebScene("keys", colour, normals, ReliefMaps.bake(heights, 8), Shading.PHONG, WebPageReliefTest.FAR, Relief.DEFAULT));
    }

    private static RgbaImage reference(Lighting l, Relief r) { return ReferenceRenderer.render(colour, normals, heights, 8, r, Shading.PHONG, l); }

    @Test void keysSwitchShadowsAndModesAndRResets() throws Exception {
        String url = page.resolve("index.html").toUri() + "#light=-3,0.5,1.2";
        Chromium.Page p = Chromium.open(url, W, H, List.of(
                Chromium.step("key", "key", "h"), Chromium.step("view"), Chromium.step("pixels"),
                Chromium.step("key", "key", "m"), Chromium.step("view"), Chromium.step("pixels"),
                Chromium.step("key", "key", "r"), Chromium.step("view")), List.of(), dir);
        assertThat(p.errors()).isEmpty();
        assertThat(p.result(1).get("view")).isEqualTo("light=-3,0.5,1.2&shader=phong&mode=default&zoom=1&shadows=off");
        ReliefRenderingTest.assertClose("web-key-h", reference(WebPageReliefTest.FAR, Relief.DEFAULT.withShadows(false)), p.image(2));
        assertThat(p.result(4).get("view")).isEqualTo("light=-3,0.5,1.2&shader=phong&mode=normals&zoom=1&shadows=off");
        ReliefRenderingTest.assertClose("web-key-m", reference(WebPageReliefTest.FAR.withMode(RenderMode.DEFAULT.withKind(RenderMode.Kind.NORMALS)),
                Relief.DEFAULT.withShadows(false)), p.image(5));
        // R: the exported view, not the link's
        assertThat(p.result(7).get("view")).isEqualTo("light=-3,0.5,1.2&shader=phong&mode=default&zoom=1");
    }

    @Test void theWheelZoomsAboutThePointerAndABadLinkEntryIsSkipped() throws Exception {
        String url = page.resolve("index.html").toUri() + "#light=x,y&mode=raking&zoom=1";
        Chromium.Page p = Chromium.open(url, W, H, List.of(
                Chromium.step("evaluate", "expression", "document.getElementById('status').textContent"), Chromium.step("view"),
                Chromium.step("wheel", "x", 24, "y", 18, "dy", -400), Chromium.step("view")), List.of(), dir);
        assertThat(p.errors()).isEmpty();
        assertThat((String) p.result(0).get("value")).startsWith("ignored in the link: light=x,y");
        assertThat(p.result(1).get("view")).isEqualTo("light=-3,0.5,1.2&shader=phong&mode=raking&zoom=1");
        String zoomed = (String) p.result(3).get("view");
        double zoom = Double.parseDouble(zoomed.replaceAll(".*zoom=([0-9.]+).*", "$1"));
        assertThat(zoom).as(zoomed).isGreaterThan(1.5);
        // the canvas point under the pointer (a quarter across, a quarter down) stays there: the view centre moves towards it
        String[] pan = zoomed.replaceAll(".*pan=([-0-9.]+,[-0-9.]+).*", "$1").split(",");
        double expected = (0.25 - 0.5) * (1 - 1 / zoom);
        assertThat(Double.parseDouble(pan[0])).as(zoomed).isCloseTo(expected, org.assertj.core.data.Offset.offset(0.01));
        assertThat(Double.parseDouble(pan[1])).as(zoomed).isCloseTo(expected, org.assertj.core.data.Offset.offset(0.01));
    }
}
