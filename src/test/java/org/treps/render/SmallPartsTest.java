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

/** Parsing, texture shrinking, map files and the light sweep. */
class SmallPartsTest {
    @TempDir Path dir;

    @Test void parsesLightsColoursAndSizes() {
        assertThat(LightOptions.position(" 0.25, -1 ,3")).containsExactly(0.25, -1, 3);
        assertThat(LightOptions.colour("#ff8000")).containsExactly(1, 128 / 255.0, 0);
        assertThat(LightOptions.size("1920x1080")).containsExactly(1920, 1080);
        List<Light> lights = LightOptions.lights(List.of("0,0,1", "1,1,1"), List.of("#0000ff"), Light.white(0, 0, 1));
        assertThat(lights).extracting(Light::blue).containsExactly(1.0, 1.0);
        assertThat(lights).extracting(Light::red).containsExactly(0.0, 0.0);
        assertThatThrownBy(() -> LightOptions.position("1,2")).isInstanceOf(BadInputException.class).hasMessageContaining("X,Y,Z");
        assertThatThrownBy(() -> LightOptions.position("1,NaN,2")).isInstanceOf(BadInputException.class);
        assertThatThrownBy(() -> LightOptions.colour("#12345")).isInstanceOf(BadInputException.class);
        assertThatThrownBy(() -> LightOptions.size("0x5")).isInstanceOf(BadInputException.class);
        assertThatThrownBy(() -> LightOptions.lights(List.of("0,0,1", "0,0,1", "0,0,1", "0,0,1", "0,0,1"), List.of(), Light.white(0, 0, 1)))
                .isInstanceOf(BadInputException.class).hasMessageContaining("at most 4");
    }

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
}
