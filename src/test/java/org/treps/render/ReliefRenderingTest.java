package org.treps.render;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.data.Offset.offset;

import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.EnumSource;
import org.junit.jupiter.params.provider.MethodSource;
import org.treps.model.HeightMap;
import org.treps.model.NormalMap;
import org.treps.model.RgbaImage;
import org.treps.render.offscreen.CanvasTextures;
import org.treps.render.offscreen.OffscreenRenderer;
import org.treps.render.reference.ReferenceRenderer;

/**
 * Shadows, parallax and occlusion on the CPU reference and on OSMesa: the geometric cases of issue 10 on both, then
 * OSMesa held to the reference. The Java 3D host is checked against the reference in Java3DReliefTest.
 */
class ReliefRenderingTest {
    /**
     * GPU versus reference: the mean channel difference at most {@value #MEAN_TOLERANCE} levels and at most
     * {@value #OUTLIER_FRACTION} of the pixels more than {@value #OUTLIER_LEVELS} apart: tight enough that a host
     * drawing the highlights from another eye than the parallax's fails (checked by putting the old viewer back: the
     * parallax scenes then measured 1.09 levels with 2.9 % outliers and 1.72 levels with 3.9 %), and one without a
     * relief term. The scenes keep away from what differs by design, occluders narrower than the 45 degree gap
     * between two baked azimuths, which the horizon map sees only in part (docs/decisions/relief-horizon-map.md):
     * their lights stand far off or along a baked azimuth, and the wall's shadow length measures that limit instead.
     * The outliers left are penumbra edges a pixel apart and parallax silhouettes on 8-bit heights. Figures per scene:
     * docs/rendering.md, "How closely the relief agrees".
     */
    static final double MEAN_TOLERANCE = 1.5, OUTLIER_FRACTION = 0.02;
    static final int OUTLIER_LEVELS = 8;

    enum Host { REFERENCE, OSMESA }

    private static OffscreenRenderer renderer;

    @BeforeAll static void open() { renderer = OffscreenRenderer.open(); }

    @AfterAll static void close() { renderer.close(); }

    static RgbaImage render(Host host, RgbaImage colour, HeightMap heights, double depth, Relief relief, Shading shading, Lighting lighting) {
        NormalMap normals = ReliefScenes.normals(heights, depth);
        if (host == Host.REFERENCE) return ReferenceRenderer.render(colour, normals, heights, depth, relief, shading, lighting);
        try (CanvasTextures t = renderer.upload(colour, normals, ReliefMaps.bake(heights, depth), n -> { throw new AssertionError(n); })) {
            return renderer.render(t, shading, lighting, relief, colour.width(), colour.height());
        }
    }

    private static final Lighting MATTE = Lighting.defaults().withMaterial(0.1, 0.9, 0, 32);

    private static double brightness(RgbaImage image, int x, int y0, int y1) { return ImageComparison.meanBrightness(image, x, y0, x + 1, y1); }

    @ParameterizedTest @EnumSource(Host.class)
    void aWallCastsAShadowAsLongAsTheGeometrySays(Host host) {
        int w = 160, h = 40, wallX = 40, wallW = 6;
        double depth = 8;
        HeightMap wall = ReliefScenes.wall(w, h, wallX, wallW);
        RgbaImage white = TestSurfaces.uniform(w, h, 0xffffff);
        // a low light off the left edge: 80 px out, 32 px up
        Lighting low = MATTE.withLight(Light.white(-0.5, 0.5, 0.2));
        RgbaImage shadowed = render(host, white, wall, depth, Relief.NONE.withShadows(true), Shading.PHONG, low);
        RgbaImage lit = render(host, white, wall, depth, Relief.NONE, Shading.PHONG, low);
        int wallRight = wallX + wallW;
        double lightX = -0.5 * w, lightZ = 0.2 * w;
        double expected = depth * (wallRight - lightX) / (lightZ - depth);   // 42 px behind the wall
        int end = wallRight + 1;
        double litLevel = brightness(lit, wallRight + 60, 10, 30), darkLevel = brightness(shadowed, wallRight + 3, 10, 30);
        // the band's end is measured on the rows through the light (18..22): the formula is the light's plane's; rows
        // further off it (10 px: 3.4 degrees) take a few per cent of their horizon from the 45-degree neighbour
        // azimuths on the GPU, which see past the canvas's top edge, and end 3-4 px earlier (docs/rendering.md, limits)
        while (end < w && brightness(shadowed, end, 18, 22) < (litLevel + darkLevel) / 2) end++;
        double ambientOnly = 0.1 * 255;
        assertThat(darkLevel).as("inside the shadow").isLessThan(ambientOnly + 0.15 * (litLevel - ambientOnly));
        assertThat(end - wallRight).as("shadow length, px").isCloseTo((int) Math.round(expected), offset(3));
        assertThat(brightness(lit, wallRight + 20, 10, 30)).as("with shadows off the band is lit").isGreaterThan(litLevel * 0.9);
        // the lit side of the wall and the ground in front of it are untouched
        assertThat(brightness(shadowed, 20, 10, 30)).isCloseTo(brightness(lit, 20, 10, 30), offset(2.0));
    }

    @ParameterizedTest @EnumSource(Host.class)
    void aFlatHeightMapIsUntouchedByShadowsAndOcclusion(Host host) {
        int w = 64, h = 48;
        RgbaImage colour = TestSurfaces.painting(w, h, 3);
        HeightMap flat = new HeightMap(w, h);
        Lighting low = Lighting.defaults().withLight(Light.white(-0.3, 0.2, 0.1));
        RgbaImage plain = render(host, colour, flat, 8, Relief.NONE, Shading.PHONG, low);
        RgbaImage relief = render(host, colour, flat, 8, Relief.DEFAULT, Shading.PHONG, low);
        assertThat(new ImageComparison(1, 0, 1).compare("relief-flat-" + host, plain, relief)).isNull();
    }

    @ParameterizedTest @EnumSource(Host.class)
    void aPlateauSeenFromTheLeftMovesRightAndTheGroundStays(Host host) {
        int w = 128, h = 128, side = 48;
        double depth = 16;
        RgbaImage colour = ReliefScenes.noise(w, h, 21);
        HeightMap plateau = ReliefScenes.plateau(w, h, side);
        Lighting above = MATTE.withLight(Light.white(0.5, 0.5, 3)).withMaterial(0.4, 0.6, 0, 32);
        RgbaImage headOn = render(host, colour, plateau, depth, Relief.NONE, Shading.PHONG, above);
        double hCanvas = depth / w, z = 1;
        for (double[] eye : new double[][] {{-0.5, 0.5, z}, {0.5, -0.5, z}}) {
            RgbaImage seen = render(host, colour, plateau, depth, Relief.NONE.withEye(new Relief.Eye(eye[0], eye[1], eye[2])), Shading.PHONG, above);
            // the plateau's centre p = (0.5, 0.5) moves away from the eye by (p - e) h / (z - h)
            double ex = (0.5 - eye[0]) * hCanvas / (z - hCanvas) * w, ey = (0.5 - eye[1]) * hCanvas / (z - hCanvas) * h;
            int lo = (w - side) / 2 + 6, hi = (w + side) / 2 - 6;
            int[] moved = ReliefScenes.bestShift(headOn, seen, lo, lo, hi, hi, 24);
            assertThat(moved[0]).as("plateau x shift for eye " + eye[0] + "," + eye[1]).isCloseTo((int) Math.round(ex), offset(1));
            assertThat(moved[1]).as("plateau y shift for eye " + eye[0] + "," + eye[1]).isCloseTo((int) Math.round(ey), offset(1));
            // ground on the side the plateau moves away from stays where it was
            int gx0 = eye[0] < 0 ? 4 : 8, gy0 = eye[1] < 0 ? 4 : 8;
            int[] ground = ReliefScenes.bestShift(headOn, seen, gx0, gy0, gx0 + 30, gy0 + 30, 6);
            assertThat(ground).containsExactly(0, 0);
        }
    }

    @ParameterizedTest @EnumSource(Host.class)
    void aPitIsDarkerWithOcclusionInItsCornersMost(Host host) {
        int w = 96, h = 96, side = 30;
        RgbaImage white = TestSurfaces.uniform(w, h, 0xffffff);
        HeightMap pit = ReliefScenes.pit(w, h, side);
        // ambient only, so what shows is the occlusion
        Lighting ambient = Lighting.defaults().withMaterial(1, 0, 0, 32);
        RgbaImage image = render(host, white, pit, 8, Relief.NONE.withOcclusion(true), Shading.PHONG, ambient);
        int c = w / 2, corner = (w - side) / 2 + 1;
        double open = brightness(image, 8, 8, 9), centre = brightness(image, c, c, c + 1), inCorner = brightness(image, corner, corner, corner + 1);
        assertThat(centre).isLessThan(open - 10);
        assertThat(inCorner).isLessThan(centre - 10);
    }

    /** Lights far off the canvas (each pixel sees it within a few degrees of a baked azimuth), or along one. */
    static Stream<Arguments> scenes() {
        Lighting far = Lighting.defaults().withLight(Light.white(-3, 0.5, 1.2));
        Lighting two = Lighting.defaults().withLights(List.of(Light.white(4, 0.5, 1.5), Light.warm(0.5, -3, 1.5)));
        return Stream.of(
                Arguments.of("blobs-shadows", Shading.PHONG, far, Relief.DEFAULT),
                Arguments.of("blobs-two-lights", Shading.BLINN_PHONG, two, Relief.DEFAULT.withLightSize(0.05)),
                Arguments.of("blobs-parallax", Shading.PHONG, far, Relief.DEFAULT.withEye(new Relief.Eye(0.3, 0.4, 1.5))),
                Arguments.of("blobs-parallax-occlusion", Shading.PHONG, far, Relief.NONE.withOcclusion(true).withEye(new Relief.Eye(-0.2, 0.1, 1.2))),
                Arguments.of("blobs-cook-torrance", Shading.COOK_TORRANCE, two, Relief.NONE.withOcclusion(true)));
    }

    @ParameterizedTest(name = "{0}") @MethodSource("scenes")
    void osMesaMatchesTheReference(String name, Shading shading, Lighting lighting, Relief relief) {
        int w = 96, h = 72;
        RgbaImage colour = TestSurfaces.painting(w, h, 5);
        HeightMap heights = ReliefScenes.blobs(w, h, 6);
        RgbaImage expected = render(Host.REFERENCE, colour, heights, 8, relief, shading, lighting);
        RgbaImage actual = render(Host.OSMESA, colour, heights, 8, relief, shading, lighting);
        assertClose("relief-" + name, expected, actual);
    }

    /** Within {@link #MEAN_TOLERANCE} and {@link #OUTLIER_FRACTION}; on failure the PNGs go to target/render-failures. */
    static void assertClose(String name, RgbaImage expected, RgbaImage actual) {
        assertThat(actual.width()).isEqualTo(expected.width());
        assertThat(actual.height()).isEqualTo(expected.height());
        int w = expected.width(), h = expected.height();
        double sum = 0;
        int outliers = 0;
        for (int i = 0; i < w * h; i++) {
            int a = expected.pixels()[i], b = actual.pixels()[i];
            for (int shift = 0; shift <= 16; shift += 8) sum += Math.abs((a >> shift & 0xff) - (b >> shift & 0xff)) / 3.0;
            if (ImageComparison.maxChannelDifference(a, b) > OUTLIER_LEVELS) outliers++;
        }
        double mean = sum / (w * h), fraction = (double) outliers / (w * h);
        if (mean > MEAN_TOLERANCE || fraction > OUTLIER_FRACTION) ImageComparison.write(name, expected, actual);
        System.out.printf("relief %s: mean difference %.2f levels, %.1f %% of pixels over %d%n", name, mean, 100 * fraction, OUTLIER_LEVELS);
        assertThat(mean).as(name + ": mean channel difference").isLessThanOrEqualTo(MEAN_TOLERANCE);
        assertThat(fraction).as(name + ": fraction of pixels over " + OUTLIER_LEVELS + " levels apart").isLessThanOrEqualTo(OUTLIER_FRACTION);
    }
}
