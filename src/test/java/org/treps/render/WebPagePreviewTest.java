package org.treps.render;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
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

/** A canvas longer than the preview's side opens progressively: its overview first, then the tiles its view needs, held to the reference. */
class WebPagePreviewTest {
    @TempDir Path dir;

    @Test void aLargeCanvasShowsItsPreviewFirstThenTheFullMaps() throws Exception {
        Chromium.assumeAvailable();
        int w = WebScene.PREVIEW_ABOVE + 52, h = 24;   // an overview 8 times smaller, 263 wide
        RgbaImage colour = TestSurfaces.painting(w, h, 9);
        HeightMap heights = ReliefScenes.blobs(w, h, 4, 80);
        NormalMap normals = ReliefScenes.normals(heights, 8);
        Lighting far = WebPageReliefTest.FAR;
        Path page = dir.resolve("long");
        WebExport.write(page, new WebScene("long", colour, normals, ReliefMaps.bake(heights, 8), Shading.PHONG, far, Relief.NONE.withOcclusion(true)));
        assertThat(Files.readString(page.resolve("preview.js"))).contains("\"width\": " + (w + 7) / 8);
        Chromium.Page p = Chromium.open(page.resolve("index.html").toUri().toString(), w, h, List.of(
                Chromium.step("evaluate", "expression", "document.getElementById('treps').dataset.firstLevel"), Chromium.step("pixels"),
                Chromium.step("evaluate", "expression", "document.getElementById('treps').dataset.firstFrameTileScripts")), List.of(), dir);
        assertThat(p.errors()).isEmpty();
        assertThat(p.result(0).get("value")).as("the first frame's maps").isEqualTo("preview");
        assertThat(p.result(2).get("value")).as("tile scripts loaded by the first frame").isEqualTo("0");
        ReliefRenderingTest.assertClose("web-full-after-preview",
                ReferenceRenderer.render(colour, normals, heights, 8, Relief.NONE.withOcclusion(true), Shading.PHONG, far), p.image(1));
    }
}
