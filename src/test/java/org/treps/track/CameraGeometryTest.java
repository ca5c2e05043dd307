package org.treps.track;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.data.Offset.offset;

import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.treps.model.BadInputException;
import org.treps.model.CameraPose;
import org.treps.model.CameraSettings;
import org.treps.track.PinholeCamera.Ray;
import org.treps.track.WindowEye.Vec;

/** Pixels to rays, the rays' nearest point and its residual, checked against cases worked out by hand. */
class CameraGeometryTest {
    private static void close(Vec a, Vec b, double tol) {
        assertThat(a.distance(b)).as(a + " vs " + b).isLessThan(tol);
    }

    @Test void theCentrePixelLooksAlongTheAxis() {
        PinholeCamera straight = new PinholeCamera(CameraPose.at(0.1, 0.2, 0.0), 60, 320, 240);
        close(straight.ray(new PixelPoint(160, 120), false).direction(), new Vec(0, 0, 1), 1e-12);
        // turned 90 - 30 degrees: yaw 30 towards +x, the axis is (sin 30, 0, cos 30)
        PinholeCamera turned = new PinholeCamera(new CameraPose(0, 0, 0, 30, 0), 60, 320, 240);
        close(turned.ray(new PixelPoint(160, 120), false).direction(), new Vec(0.5, 0, Math.sqrt(3) / 2), 1e-12);
        PinholeCamera tipped = new PinholeCamera(new CameraPose(0, 0, 0, 0, -45), 60, 320, 240);
        close(tipped.ray(new PixelPoint(160, 120), false).direction(), new Vec(0, -Math.sqrt(0.5), Math.sqrt(0.5)), 1e-12);
    }

    @Test void theFrameEdgeIsHalfTheFieldOfViewOffTheAxis() {
        // a 60 degree lens: the right edge of the image is 30 degrees to the camera's right, which is the screen's -x
        PinholeCamera c = new PinholeCamera(CameraPose.at(0, 0, 0), 60, 320, 240);
        Vec d = c.ray(new PixelPoint(320, 120), false).direction();
        close(d, new Vec(-0.5, 0, Math.sqrt(3) / 2), 1e-12);
        // mirrored, the same pixel is the image's left edge
        close(c.ray(new PixelPoint(320, 120), true).direction(), new Vec(0.5, 0, Math.sqrt(3) / 2), 1e-12);
        // below the centre is down (-y)
        assertThat(c.ray(new PixelPoint(160, 200), false).direction().y()).isNegative();
    }

    @Test void projectAndRayAreInverse() {
        Random rnd = new Random(24);
        for (int i = 0; i < 200; i++) {
            PinholeCamera c = new PinholeCamera(new CameraPose(rnd.nextGaussian(), rnd.nextGaussian(), 0.05, 60 * rnd.nextDouble() - 30,
                    40 * rnd.nextDouble() - 20), 40 + 50 * rnd.nextDouble(), 320, 240);
            Vec p = c.origin().plus(c.forward().times(0.5 + 3 * rnd.nextDouble())).plus(new Vec(0.3 * rnd.nextGaussian(), 0.2 * rnd.nextGaussian(), 0));
            PixelPoint px = c.project(p);
            Ray r = c.ray(px, false);
            assertThat(r.distance(p)).isLessThan(1e-9);
            close(c.atDepth(r, c.depth(p)), p, 1e-9);
        }
    }

    @Test void theScreenEyeOfOneStraightCameraIsUnchanged() {
        // the window mode's formula before several cameras: (cx - du z / f, cy - dv z / f, cz + z)
        CameraSettings s = CameraSettings.defaults();
        double f = DistanceEstimator.focalPixels(320, s.fovDegrees());
        Vec e = WindowEye.eyeInScreen(new PixelPoint(200, 100), 1.5, 320, 240, false, s);
        close(e, new Vec(s.cameraXM() - 40 * 1.5 / f, s.cameraYM() + 20 * 1.5 / f, s.cameraZM() + 1.5), 1e-12);
    }

    @Test void twoRaysThroughOnePointMeetThereWithNoResidual() {
        Vec eye = new Vec(0.4, 0.1, 1.7);
        Vec a = new Vec(-0.45, 0.36, 0.02), b = new Vec(0.45, 0.36, 0.02);
        Triangulation.Result r = Triangulation.nearest(List.of(new Ray(a, eye.minus(a).unit()), new Ray(b, eye.minus(b).unit())));
        close(r.point(), eye, 1e-9);
        assertThat(r.residual()).isLessThan(1e-9);
    }

    @Test void skewRaysMeetHalfWayWithHalfTheirGapAsResidual() {
        // x axis at z = 0 and the y axis shifted to z = 0.2: nearest point (0, 0, 0.1), each 0.1 away
        Triangulation.Result r = Triangulation.nearest(List.of(new Ray(new Vec(-1, 0, 0), new Vec(1, 0, 0)),
                new Ray(new Vec(0, -1, 0.2), new Vec(0, 1, 0))));
        close(r.point(), new Vec(0, 0, 0.1), 1e-12);
        assertThat(r.residual()).isCloseTo(0.1, offset(1e-12));
    }

    @Test void threeNoisyRaysAgreeWithTheNaiveMinimum() {
        Random rnd = new Random(7);
        Vec eye = new Vec(0.2, 0.05, 1.4);
        List<Ray> rays = new java.util.ArrayList<>();
        for (Vec o : new Vec[] {new Vec(-0.45, 0.36, 0), new Vec(0, 0.36, 0), new Vec(0.45, 0.36, 0)})
            rays.add(new Ray(o, eye.plus(new Vec(0.01 * rnd.nextGaussian(), 0.01 * rnd.nextGaussian(), 0.01 * rnd.nextGaussian())).minus(o).unit()));
        Triangulation.Result r = Triangulation.nearest(rays);
        // the least-squares point: no step of 1 mm in any direction lowers the summed squared distance
        double best = sum(rays, r.point());
        for (Vec step : new Vec[] {new Vec(1e-3, 0, 0), new Vec(-1e-3, 0, 0), new Vec(0, 1e-3, 0), new Vec(0, -1e-3, 0), new Vec(0, 0, 1e-3), new Vec(0, 0, -1e-3)})
            assertThat(sum(rays, r.point().plus(step))).isGreaterThan(best);
        assertThat(r.point().distance(eye)).isLessThan(0.03);
    }

    @Test void parallelRaysHaveNoNearestPoint() {
        assertThat(Triangulation.nearest(List.of(new Ray(new Vec(0, 0, 0), new Vec(0, 0, 1)), new Ray(new Vec(1, 0, 0), new Vec(0, 0, 1))))).isNull();
    }

    @Test void faceSizeDepthPutsThePointAlongTheRay() {
        PinholeCamera c = new PinholeCamera(new CameraPose(0.45, 0.36, 0.02, 40, -8), 70, 320, 240);
        Ray r = c.ray(new PixelPoint(100, 150), false);
        Vec p = c.atDepth(r, 2.0);
        assertThat(c.depth(p)).isCloseTo(2.0, offset(1e-12));
        assertThat(r.distance(p)).isLessThan(1e-12);
    }

    @Test void aPoseFacingAwayIsRefused() {
        assertThatThrownBy(() -> new CameraPose(0, 0, 0, 95, 0)).isInstanceOf(BadInputException.class).hasMessageContaining("faces away");
        assertThatThrownBy(() -> new CameraPose(0, 0, 0, 0, -85)).isInstanceOf(BadInputException.class).hasMessageContaining("faces away");
    }

    private static double sum(List<Ray> rays, Vec p) {
        double s = 0;
        for (Ray r : rays) s += r.distance(p) * r.distance(p);
        return s;
    }
}
