package org.treps.rti;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.treps.model.RgbaImage;
import org.treps.render.Light;

/** The least-squares fit on images made from known coefficients, and on bad light sets. */
class RtiFitTest {
    /** Every pixel's luminance is exactly a PTM polynomial, so the fit must give its coefficients back. */
    @Test void recoversTheCoefficientsOfAnExactPolynomial() {
        double[] coeff = {0.5, 0.1, -0.2, -0.15, 0.05, -0.1};   // 1, x, y, x², xy, y²
        List<Light> lights = LightDome.lights(40);
        int colour = 0xff8040;
        RtiFit.Result fit = RtiFit.fit(RtiBasis.PTM, RtiFit.Colour.LRGB, lights, l -> {
            double[] b = RtiBasis.PTM.weights(l.x(), l.y(), l.z());
            double lum = 0;
            for (int k = 0; k < 6; k++) lum += coeff[k] * b[k];
            int r = (int) Math.round(255 * lum), g = (int) Math.round(255 * lum * 0x80 / 255.0), bl = (int) Math.round(255 * lum * 0x40 / 255.0);
            return RtiSurfaces.uniform(3, 2, r << 16 | g << 8 | bl);
        });
        for (int k = 0; k < 6; k++) assertThat((double) fit.planes()[3 + k][4]).as("coefficient %d", k).isCloseTo(coeff[k], within(0.01));
        assertThat((double) fit.planes()[0][0]).isCloseTo(1.0, within(0.003));   // red is the brightest channel
        assertThat((double) fit.planes()[1][0]).isCloseTo(0x80 / 255.0, within(0.005));
        assertThat((double) fit.planes()[2][0]).isCloseTo(0x40 / 255.0, within(0.005));
    }

    @Test void hshFitReproducesItsOwnBasisFunctions() {
        List<Light> lights = LightDome.lights(60);
        // channel c of the image is basis function c+1 (shifted into 0..1): the fit must find that coefficient alone
        RtiFit.Result fit = RtiFit.fit(RtiBasis.HSH, RtiFit.Colour.RGB, lights, l -> {
            double[] b = RtiBasis.HSH.weights(l.x(), l.y(), l.z());
            int r = (int) Math.round(255 * (0.5 + 0.3 * b[1])), g = (int) Math.round(255 * (0.5 + 0.3 * b[2])), bl = (int) Math.round(255 * (0.5 + 0.3 * b[3]));
            return RtiSurfaces.uniform(2, 2, r << 16 | g << 8 | bl);
        });
        double dc = 0.5 * Math.sqrt(2 * RtiBasis.OPENLIME_PI);   // 0.5 = dc · 1/sqrt(2π)
        assertThat((double) fit.planes()[0][0]).isCloseTo(dc, within(0.01));
        assertThat((double) fit.planes()[3 + 0][0]).isCloseTo(0.3, within(0.01));   // coefficient 1 of red
        assertThat((double) fit.planes()[3 + 1][0]).isCloseTo(0, within(0.01));     // coefficient 1 of green
        assertThat((double) fit.planes()[6 + 1][0]).isCloseTo(0.3, within(0.01));   // coefficient 2 of green
        assertThat((double) fit.planes()[9 + 2][0]).isCloseTo(0.3, within(0.01));   // coefficient 3 of blue
    }

    @Test void lightsOnOneRingCannotDetermineAPtm() {
        // all at one elevation: 1 and x² + y² are the same function there
        List<Light> ring = java.util.stream.IntStream.range(0, 12).mapToObj(i -> LightDome.fromAngles(0.5, i * Math.PI / 6)).toList();
        assertThatThrownBy(() -> RtiFit.pseudoInverse(RtiBasis.PTM, ring)).hasMessageContaining("do not determine");
    }

    @Test void pointLightsAreRefused() {
        List<Light> lights = new java.util.ArrayList<>(LightDome.lights(8));
        lights.set(3, Light.white(0.5, 0.5, 1));
        assertThatThrownBy(() -> RtiFit.pseudoInverse(RtiBasis.PTM, lights)).hasMessageContaining("directional");
    }

    @Test void theDomeSpreadsItsLightsAboveFifteenDegrees() {
        List<Light> lights = LightDome.lights(48);
        assertThat(lights).hasSize(48).allMatch(Light::directional);
        double zMin = Math.sin(Math.toRadians(LightDome.MIN_ELEVATION_DEGREES));
        assertThat(lights).allSatisfy(l -> {
            assertThat(l.z()).isGreaterThanOrEqualTo(zMin);
            assertThat(l.x() * l.x() + l.y() * l.y() + l.z() * l.z()).isCloseTo(1, within(1e-12));
        });
        // every quadrant of azimuth gets about a quarter
        long rightTop = lights.stream().filter(l -> l.x() > 0 && l.y() > 0).count();
        assertThat(rightTop).isBetween(9L, 15L);
        assertThat(LightDome.heldOut(4)).noneMatch(lights::contains);
    }

    @Test void fittedResultRelightsLikeItsCoefficients() {
        RtiSurfaces.Surface s = RtiSurfaces.dome(24, 24, 9);
        List<Light> lights = LightDome.lights(30);
        DiffuseImages images = new DiffuseImages(s.colour(), s.normals());
        RtiFit.Result fit = RtiFit.fit(RtiBasis.HSH, RtiFit.Colour.RGB, lights, images::image);
        RgbaImage exact = images.image(lights.get(7)), relit = fit.relight(lights.get(7));
        assertThat(Psnr.of(exact, relit)).isGreaterThan(30);
    }
}
