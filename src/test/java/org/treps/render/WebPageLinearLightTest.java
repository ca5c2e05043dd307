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
 * Linear light on the page in Chromium: a page exported in linear light (a capture's) compiles LINEAR_LIGHT and matches
 * the CPU reference; the L key, the "Linear light" button and the fragment's {@code linear=on|off} switch it either way,
 * each frame then matching the reference of the mode switched to, and the exported choice is the default.
 */
class WebPageLinearLightTest {
    static final int W = 96, H = 72, DEPTH = 8;
    static final Lighting ON = WebPageReliefTest.FAR.withLinearLight(true), OFF = ON.withLinearLight(false);
    static final String BUTTON = "(() => { const b = document.getElementById('linear'); return b.textContent + ' ' + b.getAttribute('aria-pressed'); })()";
    @TempDir static Path dir;
    static RgbaImage colour, linear, stored;
    static HeightMap heights;
    static NormalMap normals;

    @BeforeAll static void references() throws Exception {
        Chromium.assumeAvailable();
        colour = TestSurfaces.painting(W, H, 5);
        heights = ReliefScenes.blobs(W, H, 6);
        normals = ReliefScenes.normals(heights, DEPTH);
        linear = ReferenceRenderer.render(colour, normals, heights, DEPTH, Relief.DEFAULT, Shading.PHONG, ON);
        stored = ReferenceRenderer.render(colour, normals, heights, DEPTH, Relief.DEFAULT, Shading.PHONG, OFF);
    }

    private static String export(String name, Lighting l) throws Exception {
        Path page = dir.resolve(name);
        WebExport.write(page, new WebScene(name, colour, normals, ReliefMaps.bake(heights, DEPTH), Shading.PHONG, l, Relief.DEFAULT));
        return page.resolve("index.html").toUri().toString();
    }

    private static Chromium.Page open(String url, List<Map<String, Object>> steps) throws Exception {
        Chromium.Page p = Chromium.open(url, W, H, steps, List.of(), dir);
        assertThat(p.errors()).as("console errors").isEmpty();
        return p;
    }

    @Test void aLinearLightPageMatchesTheReferenceAndNotTheStoredColourLit() throws Exception {
        Chromium.Page p = open(export("linear", ON), List.of(Chromium.step("pixels"), Chromium.step("view"),
                Chromium.step("evaluate", "expression", BUTTON)));
        ReliefRenderingTest.assertClose("web-linear-light", linear, p.image(0));
        assertThat(meanDifference(linear, stored)).as("the switch changes this frame").isGreaterThan(2 * ReliefRenderingTest.MEAN_TOLERANCE);
        // the export's choice is the default: no entry in the fragment, the button says so
        assertThat(p.result(1).get("view")).isEqualTo("light=-3,0.5,1.2&shader=phong&mode=default&zoom=1");
        assertThat(p.result(2).get("value")).isEqualTo("Linear light: on true");
    }

    @Test void aPageExportedAsStoredSwitchesToLinearLightByKeyButtonAndLink() throws Exception {
        Chromium.Page p = open(export("stored", OFF), List.of(
                Chromium.step("pixels"), Chromium.step("evaluate", "expression", BUTTON),
                Chromium.step("key", "key", "l"), Chromium.step("view"), Chromium.step("pixels"), Chromium.step("evaluate", "expression", BUTTON),
                Chromium.step("click", "selector", "#linear"), Chromium.step("view"), Chromium.step("pixels"),
                Chromium.step("hash", "hash", "#light=-3,0.5,1.2&linear=on"), Chromium.step("pixels")));
        ReliefRenderingTest.assertClose("web-linear-default-off", stored, p.image(0));
        assertThat(p.result(1).get("value")).isEqualTo("Linear light: off false");
        assertThat(p.result(3).get("view")).isEqualTo("light=-3,0.5,1.2&shader=phong&mode=default&zoom=1&linear=on");
        ReliefRenderingTest.assertClose("web-linear-key-on", linear, p.image(4));
        assertThat(p.result(5).get("value")).isEqualTo("Linear light: on true");
        assertThat(p.result(7).get("view")).isEqualTo("light=-3,0.5,1.2&shader=phong&mode=default&zoom=1");
        ReliefRenderingTest.assertClose("web-linear-button-off", stored, p.image(8));
        ReliefRenderingTest.assertClose("web-linear-link-on", linear, p.image(10));
    }

    @Test void aLinkSwitchesALinearLightPageOffAndTheKeyBackOn() throws Exception {
        Chromium.Page p = open(export("linear-link", ON) + "#linear=off", List.of(
                Chromium.step("view"), Chromium.step("pixels"), Chromium.step("evaluate", "expression", BUTTON),
                Chromium.step("key", "key", "L"), Chromium.step("view"), Chromium.step("pixels")));
        assertThat(p.result(0).get("view")).isEqualTo("light=-3,0.5,1.2&shader=phong&mode=default&zoom=1&linear=off");
        ReliefRenderingTest.assertClose("web-linear-link-off", stored, p.image(1));
        assertThat(p.result(2).get("value")).isEqualTo("Linear light: off false");
        assertThat(p.result(4).get("view")).isEqualTo("light=-3,0.5,1.2&shader=phong&mode=default&zoom=1");
        ReliefRenderingTest.assertClose("web-linear-key-back-on", linear, p.image(5));
    }

    private static double meanDifference(RgbaImage a, RgbaImage b) {
        double sum = 0;
        for (int i = 0; i < a.pixels().length; i++)
            for (int shift = 0; shift <= 16; shift += 8) sum += Math.abs((a.pixels()[i] >> shift & 0xff) - (b.pixels()[i] >> shift & 0xff)) / 3.0;
        return sum / a.pixels().length;
    }
}
