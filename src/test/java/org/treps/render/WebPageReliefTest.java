package org.treps.render;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import java.util.ArrayList;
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
 * The web page, the fourth host, held to the CPU reference in a real headless Chromium (SwiftShader WebGL 2), within
 * the tolerance of the other GPU hosts (ReliefRenderingTest): the views are reached as a visitor reaches them, through
 * the URL fragment, the pointer and a finger, and each frame is read back from the canvas.
 */
class WebPageReliefTest {
    static final int W = 96, H = 72;
    static final double DEPTH = 8;

    @TempDir static Path dir;
    static RgbaImage colour;
    static HeightMap heights;
    static NormalMap normals;

    @BeforeAll static void scene() throws Exception {
        Chromium.assumeAvailable();
        colour = TestSurfaces.painting(W, H, 5);
        heights = ReliefScenes.blobs(W, H, 6);
        normals = ReliefScenes.normals(heights, DEPTH);
    }

    private static Path export(String name, RgbaImage c, HeightMap h, NormalMap n, Shading shading, Lighting lighting, Relief relief) {
        Path out = dir.resolve(name);
        WebExport.write(out, new WebScene(name, c, n, ReliefMaps.bake(h, DEPTH), shading, lighting, relief));
        return out;
    }

    private static Chromium.Page open(Path folder, String fragment, List<Map<String, Object>> steps) throws Exception {
        return Chromium.open(folder.resolve("index.html").toUri() + fragment, W, H, steps, List.of(), dir);
    }

    private static RgbaImage reference(Shading shading, Lighting lighting, Relief relief) {
        return ReferenceRenderer.render(colour, normals, heights, DEPTH, relief, shading, lighting);
    }

    /** A light far off the canvas (the scenes of ReliefRenderingTest: each pixel sees it near a baked azimuth). */
    static final Lighting FAR = Lighting.defaults().withLight(Light.white(-3, 0.5, 1.2));

    @Test void theFragmentsViewsMatchTheReferenceWithShadowsOnAndOff() throws Exception {
        Path page = export("far", colour, heights, normals, Shading.PHONG, FAR, Relief.DEFAULT);
        String[] views = {"", "shadows=off&occlusion=off", "eye=0.3,0.4,1.5", "shader=blinn-phong&shininess=128",
                "mode=specular-enhancement", "mode=diffuse-gain", "mode=normals", "varnish=0.6", "shader=cook-torrance&shadows=off"};
        List<Map<String, Object>> steps = new ArrayList<>();
        for (String v : views) {
            if (!v.isEmpty()) steps.add(Chromium.step("hash", "hash", "light=-3,0.5,1.2&" + v));
            steps.add(Chromium.step("pixels"));
        }
        Chromium.Page p = open(page, "", steps);
        assertThat(p.errors()).as("console errors").isEmpty();
        Lighting blinn = FAR.withShininess(128);
        RgbaImage[] expected = {
                reference(Shading.PHONG, FAR, Relief.DEFAULT),
                reference(Shading.PHONG, FAR, Relief.NONE),
                reference(Shading.PHONG, FAR, Relief.DEFAULT.withEye(new Relief.Eye(0.3, 0.4, 1.5))),
                reference(Shading.BLINN_PHONG, blinn, Relief.DEFAULT),
                reference(Shading.PHONG, FAR.withMode(RenderMode.DEFAULT.withKind(RenderMode.Kind.SPECULAR_ENHANCEMENT)), Relief.DEFAULT),
                reference(Shading.PHONG, FAR.withMode(RenderMode.DEFAULT.withKind(RenderMode.Kind.DIFFUSE_GAIN)), Relief.DEFAULT),
                reference(Shading.PHONG, FAR.withMode(RenderMode.DEFAULT.withKind(RenderMode.Kind.NORMALS)), Relief.DEFAULT),
                reference(Shading.PHONG, FAR.withVarnish(new Varnish(0.6, Varnish.DEFAULT_ROUGHNESS, Varnish.DEFAULT_BLUR_TEXELS)), Relief.DEFAULT),
                reference(Shading.COOK_TORRANCE, FAR, Relief.NONE.withOcclusion(true))};
        int frame = 0;
        for (int i = 0; i < views.length; i++) {
            if (i > 0) frame++;   // the hash step's result
            ReliefRenderingTest.assertClose("web-" + (views[i].isEmpty() ? "default" : views[i].replaceAll("[^a-z0-9.]+", "-")), expected[i], p.image(frame));
            frame++;
        }
        // shadows change this scene's frame, so a page that ignored them would fail the first comparison
        assertThat(meanDifference(expected[0], expected[1])).isGreaterThan(2 * ReliefRenderingTest.MEAN_TOLERANCE);
    }

    @Test void twoLightsAndAWiderLightMatchTheReference() throws Exception {
        Lighting two = Lighting.defaults().withLights(List.of(Light.white(4, 0.5, 1.5), Light.warm(0.5, -3, 1.5)));
        Relief wide = Relief.DEFAULT.withLightSize(0.05);
        Path page = export("two", colour, heights, normals, Shading.BLINN_PHONG, two, wide);
        Chromium.Page p = open(page, "", List.of(Chromium.step("pixels")));
        assertThat(p.errors()).isEmpty();
        ReliefRenderingTest.assertClose("web-two-lights", reference(Shading.BLINN_PHONG, two, wide), p.image(0));
    }

    @Test void mapsWithoutAHeightFieldAreLitWithoutRelief() throws Exception {
        Path out = dir.resolve("flat-relief");
        WebExport.write(out, new WebScene("no height", colour, normals, null, Shading.PHONG, FAR, Relief.DEFAULT));
        // shadows=on in the link: without a height field there is nothing to cast them, as on the desktop
        Chromium.Page p = open(out, "#light=0.2,0.3,0.5&shadows=on", List.of(Chromium.step("compileAll"), Chromium.step("pixels")));
        assertThat(p.errors()).isEmpty();
        assertThat((List<?>) p.result(0).get("failures")).isEmpty();
        Lighting l = FAR.withLight(Light.white(0.2, 0.3, 0.5));
        ReliefRenderingTest.assertClose("web-no-height", ReferenceRenderer.render(colour, normals, Shading.PHONG, l), p.image(1));
    }

    @Test void aLinkWithAFragmentOpensThatView() throws Exception {
        Path page = export("link", colour, heights, normals, Shading.PHONG, FAR, Relief.DEFAULT);
        String view = "light=0.7,0.2,0.4&shader=cook-torrance&mode=raking&zoom=1&raking-azimuth=45";
        Chromium.Page p = open(page, "#" + view, List.of(Chromium.step("view"), Chromium.step("pixels")));
        assertThat(p.errors()).isEmpty();
        assertThat(p.result(0).get("view")).isEqualTo(view);
        assertThat(p.result(0).get("hash")).isEqualTo("#" + view);
        Lighting raking = FAR.withLight(Light.white(0.7, 0.2, 0.4)).withMode(RenderMode.DEFAULT.withKind(RenderMode.Kind.RAKING).withRaking(10, 45));
        ReliefRenderingTest.assertClose("web-link-raking", reference(Shading.COOK_TORRANCE, raking, Relief.DEFAULT), p.image(1));
    }

    @Test void aDragMovesTheLightAndTheLitSideOfARidgeWithIt() throws Exception {
        // a ridge down the middle, lit from a low light: the flank towards the light is the bright one
        HeightMap smooth = new HeightMap(W, H);
        for (int yy = 0; yy < H; yy++)
            for (int x = 0; x < W; x++) {
                double d = (x + 0.5 - W / 2.0) / 12;
                smooth.set(x, yy, (float) Math.max(0, 1 - d * d));
            }
        NormalMap n = ReliefScenes.normals(smooth, DEPTH);
        RgbaImage white = TestSurfaces.uniform(W, H, 0xd0d0d0);
        Lighting low = Lighting.defaults().withLight(Light.white(0.1, 0.5, 0.15)).withMaterial(0.1, 0.9, 0, 32);
        Path page = export("ridge", white, smooth, n, Shading.PHONG, low, Relief.NONE);
        int y = H / 2;
        Chromium.Page p = open(page, "", List.of(
                Chromium.step("drag", "from", List.of(10, y), "to", List.of(W - 10, y)), Chromium.step("view"), Chromium.step("pixels"),
                Chromium.step("touchDrag", "from", List.of(W - 10, y), "to", List.of(8, y)), Chromium.step("view"), Chromium.step("pixels")));
        assertThat(p.errors()).isEmpty();
        int left = W / 2 - 7, right = W / 2 + 5;   // on the ridge's two flanks
        for (int[] at : new int[][] {{1, 2, 1}, {4, 5, -1}}) {
            String view = (String) p.result(at[0]).get("view");
            double lx = Double.parseDouble(view.replaceAll(".*light=([-0-9.]+),.*", "$1"));
            RgbaImage frame = p.image(at[1]);
            double l = ImageComparison.meanBrightness(frame, left, 10, left + 2, H - 10), r = ImageComparison.meanBrightness(frame, right, 10, right + 2, H - 10);
            // the drag ends at the right (the light follows the pointer there), the finger's at the left
            if (at[2] > 0) assertThat(lx).as(view).isGreaterThan(0.8); else assertThat(lx).as(view).isLessThan(0.2);
            if (at[2] > 0) assertThat(r).as("right flank lit after the drag to the right").isGreaterThan(l + 20);
            else assertThat(l).as("left flank lit after the finger's drag to the left").isGreaterThan(r + 20);
            double ly = Double.parseDouble(view.replaceAll(".*light=[-0-9.]+,([-0-9.]+),.*", "$1"));
            double lz = Double.parseDouble(view.replaceAll(".*light=[-0-9.]+,[-0-9.]+,([-0-9.]+).*", "$1"));
            RgbaImage expected = ReferenceRenderer.render(white, n, smooth, DEPTH, Relief.NONE, Shading.PHONG, low.withLight(Light.white(lx, ly, lz)));
            ReliefRenderingTest.assertClose("web-ridge-" + at[0], expected, frame);
        }
    }

    private static double meanDifference(RgbaImage a, RgbaImage b) {
        double sum = 0;
        for (int i = 0; i < a.pixels().length; i++)
            for (int s = 0; s <= 16; s += 8) sum += Math.abs((a.pixels()[i] >> s & 0xff) - (b.pixels()[i] >> s & 0xff)) / 3.0;
        return sum / a.pixels().length;
    }
}
