package org.treps.render;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.data.Offset.offset;

import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.util.List;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.treps.model.BadInputException;
import org.treps.model.NormalMap;
import org.treps.model.RgbaImage;
import org.treps.render.viewer.LightSweep;

/** Texture shrinking, map files, the light sweep and the off-axis frustum. */
class SmallPartsTest {
    @TempDir Path dir;

    @Test void shrinkingAveragesBlocksAndKeepsNormalsUnit() {
        assertThat(TextureFit.factor(100, 60, 32)).isEqualTo(4);
        assertThat(TextureFit.factor(32, 32, 32)).isEqualTo(1);
        RgbaImage image = new RgbaImage(3, 2, new int[] {0xff000000, 0xff0000ff, 0xff000000, 0xff0000ff, 0xff000000, 0xff0000ff});
        RgbaImage small = TextureFit.shrink(image, 2);
        assertThat(small.width()).isEqualTo(2);
        assertThat(small.argb(0, 0) & 0xff).isEqualTo(128);   // (0 + 255 + 255 + 0) / 4, rounded
        assertThat(small.argb(1, 0) & 0xff).isEqualTo(128);   // the partial edge block averages its two pixels, not four
        NormalMap n = TestSurfaces.bumpy(30, 20, 3);
        NormalMap s = TextureFit.shrink(n, 3);
        for (int y = 0; y < s.height(); y++)
            for (int x = 0; x < s.width(); x++)
                assertThat(Math.sqrt(s.x(x, y) * s.x(x, y) + s.y(x, y) * s.y(x, y) + s.z(x, y) * s.z(x, y))).isCloseTo(1, offset(1e-5));
    }

    @Test void readsSixteenBitNormalMaps() throws Exception {
        BufferedImage b = new BufferedImage(new java.awt.image.ComponentColorModel(java.awt.color.ColorSpace.getInstance(java.awt.color.ColorSpace.CS_sRGB),
                false, false, java.awt.Transparency.OPAQUE, java.awt.image.DataBuffer.TYPE_USHORT),
                java.awt.image.Raster.createInterleavedRaster(java.awt.image.DataBuffer.TYPE_USHORT, 2, 1, 3, null), false, null);
        b.getRaster().setPixel(0, 0, new int[] {65535, 32768, 32768});   // +x
        b.getRaster().setPixel(1, 0, new int[] {32768, 32768, 65535});   // +z
        Path file = dir.resolve("n16.png");
        ImageIO.write(b, "png", file.toFile());
        NormalMap n = org.treps.io.maps.NormalMapFiles.read(file, 2, 1, org.treps.model.YAxis.UP);
        assertThat(n.x(0, 0)).isCloseTo(1f, offset(1e-3f));
        assertThat(n.z(1, 0)).isCloseTo(1f, offset(1e-3f));
    }

    @Test void eightBitNormalPngsRoundTripThroughTheTextureEncodingWithinOneStep() throws Exception {
        NormalMap n = TestSurfaces.bumpy(20, 10, 4);
        Path[] files = TestSurfaces.writePngs(dir, TestSurfaces.painting(20, 10, 5), n);
        byte[] before = NormalTexture.encode(n, 1), after = NormalTexture.encode(org.treps.io.maps.NormalMapFiles.read(files[1], 20, 10, org.treps.model.YAxis.UP), 1);
        // reading renormalises the decoded 8-bit vector, which can move a component by one step
        for (int i = 0; i < before.length; i++) assertThat(Math.abs((before[i] & 0xff) - (after[i] & 0xff))).isLessThanOrEqualTo(1);
    }

    @Test void theSweepCirclesOverTheCanvasAtTheLightsHeight() {
        var sweep = LightSweep.ellipse(Light.warm(0.5, 0.5, 0.7), 40);
        Light start = sweep.apply(0), quarter = sweep.apply(10), back = sweep.apply(40);
        assertThat(start.x()).isCloseTo(0.9, offset(1e-9));
        assertThat(quarter.y()).isCloseTo(0.8, offset(1e-9));
        assertThat(back.x()).isCloseTo(start.x(), offset(1e-9));
        assertThat(quarter.z()).isEqualTo(0.7);
        assertThat(quarter.rgb()).isEqualTo(Light.warm(0, 0, 0).rgb());
    }

    @Test void lightingRejectsNonsense() {
        Lighting l = Lighting.defaults();
        assertThatThrownBy(() -> l.withShininess(0)).isInstanceOf(IllegalArgumentException.class);
        assertThatThrownBy(() -> l.withMicrofacets(0.3, 1.5)).isInstanceOf(IllegalArgumentException.class);
        assertThatThrownBy(() -> l.withViewer(0.5, 0.5, -1)).isInstanceOf(IllegalArgumentException.class);
        assertThatThrownBy(() -> l.withLights(List.of())).isInstanceOf(IllegalArgumentException.class);
        assertThat(Shading.parse("Blinn-Phong")).isEqualTo(Shading.BLINN_PHONG);
        assertThatThrownBy(() -> Shading.parse("toon")).isInstanceOf(BadInputException.class).hasMessageContaining("cook-torrance");
    }

    @Test void theOffAxisFrustumKeepsTheWindowEdgesOnTheFrameEdges() {
        double aspect = 0.75;
        for (double[] eye : new double[][] {{0.5, 0.375, 2}, {-0.4, 0.1, 1.2}, {1.3, 0.9, 0.5}}) {
            OffAxisFrustum f = OffAxisFrustum.through(aspect, eye[0], eye[1], eye[2], 0.05, 20);
            // the window's corners (centre frame, y up) land on the frame's corners, wherever the eye is
            double[] topLeft = f.project(-0.5, aspect / 2, 0), bottomRight = f.project(0.5, -aspect / 2, 0);
            assertThat(new double[] {topLeft[0], topLeft[1], bottomRight[0], bottomRight[1]})
                    .containsExactly(new double[] {-1, 1, 1, -1}, offset(1e-9));
            assertThat(f.project(0, 0, 0)[0]).isBetween(-1.0, 1.0);
        }
        OffAxisFrustum centred = OffAxisFrustum.through(aspect, 0.5, aspect / 2, 2, 0.1, 10);
        assertThat(centred.left()).isCloseTo(-centred.right(), offset(1e-12));
        assertThat(centred.right()).isCloseTo(0.5 * 0.1 / 2, offset(1e-12));
        // a point raised h above the window, seen from the left, shows to the right of its foot by x*h/(z-h)
        OffAxisFrustum left = OffAxisFrustum.through(1, 0.0, 0.5, 2, 0.05, 20);
        double h = 0.1, shift = (0.5 - 0.0) * h / (2 - h);
        assertThat(left.project(0, 0, h)[0] / 2).isCloseTo(shift, offset(1e-9));   // NDC: half a window width is 1
        assertThat(left.scaled(2).project(0, 0, 2 * h)[0]).isCloseTo(left.project(0, 0, h)[0], offset(1e-12));
        assertThatThrownBy(() -> OffAxisFrustum.through(1, 0.5, 0.5, 0, 0.1, 1)).isInstanceOf(IllegalArgumentException.class);
    }

    @Test void litShadersShareOneSplicedPart() {
        for (Shading s : List.of(Shading.PHONG, Shading.BLINN_PHONG, Shading.COOK_TORRANCE)) {
            String src = ShaderSource.fragment(s, 2, List.of("SHADOWS"));
            assertThat(src).startsWith("#version 120\n#define LIGHT_SLOTS 2\n#define SHADOWS\n");
            assertThat(src).doesNotContainPattern("(?m)^\\s*#include").contains("void main()").contains("float specularTerm(");
            assertThat(src.indexOf("float specularTerm(")).isLessThan(src.indexOf("void main()"));
        }
        assertThatThrownBy(() -> ShaderSource.fragment(Shading.PHONG, 1, List.of("bad name"))).isInstanceOf(IllegalArgumentException.class);
    }
}
