package org.treps.track.roomlight;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.opencv.core.CvType;
import org.opencv.core.Mat;
import org.opencv.core.Scalar;
import org.treps.model.CameraPose;
import org.treps.model.CameraSettings;
import org.treps.model.RoomLight;
import org.treps.track.OpenCv;
import org.treps.track.PinholeCamera;
import org.treps.track.PixelPoint;
import org.treps.track.WindowEye.Vec;

/**
 * {@link RoomLightEstimator#pixelOf}, where the calibration dialog draws a lamp's ring, against the estimator's own
 * pixel-to-direction mapping at a rig camera's pose: it must undo it exactly, whatever the yaw and pitch.
 */
class RoomLightPixelTest {
    static final int W = 320, H = 240;

    static List<CameraPose> poses() {
        List<CameraPose> out = new java.util.ArrayList<>();
        double[][] places = {{0, 0.17, 0.02}, {-0.45, 0.36, 0.02}, {0.6, -0.3, 0.15}};
        int k = 0;
        for (double yaw : new double[] {-60, -40, -15, 0, 25, 60})
            for (double pitch : new double[] {-20, -8, 0, 20}) {
                double[] p = places[k++ % places.length];
                out.add(new CameraPose(p[0], p[1], p[2], yaw, pitch));
            }
        return out;
    }

    static double focal(double fovDegrees) { return (W / 2.0) / Math.tan(Math.toRadians(fovDegrees) / 2); }

    /** The lamp the estimator reports for a region centred at pixel {@code (x, y)}: its forward mapping. */
    static RoomLight.Lamp lampAt(double x, double y, double fovDegrees, CameraPose pose) {
        double[] d = RoomLightEstimator.direction(x - W / 2.0, y - H / 2.0, focal(fovDegrees), pose);
        return new RoomLight.Lamp(d[0], d[1], d[2], 1, 1, 1, 1);
    }

    @Test void pixelToDirectionToPixelComesBackForEveryPoseAcrossTheFrame() {
        double worst = 0;
        int n = 0;
        for (CameraPose pose : poses())
            for (double fov : new double[] {50, 70, 90})
                for (double x = 0.5; x < W; x += 29.5)
                    for (double y = 0.5; y < H; y += 21.5) {
                        double[] p = RoomLightEstimator.pixelOf(lampAt(x, y, fov, pose), fov, pose, W, H);
                        assertThat(p).as("pixel %.1f, %.1f at %s, fov %.0f", x, y, pose, fov).isNotNull();
                        worst = Math.max(worst, Math.hypot(p[0] - x, p[1] - y));
                        n++;
                    }
        assertThat(n).isGreaterThan(2000);
        assertThat(worst).as("the worst round trip, px").isLessThan(0.01);
    }

    /** The estimator's whole measurement, not only its mapping: a small bright square's ring lands on its centre. */
    @Test void aMeasuredLampsPixelIsWhereItsRegionIs() {
        OpenCv.load();
        int[][] squares = {{40, 30}, {250, 60}, {160, 200}};
        for (CameraPose pose : List.of(new CameraPose(-0.45, 0.36, 0.02, -40, -8), new CameraPose(0.45, 0.36, 0.02, 40, 15))) {
            for (int[] sq : squares) {
                Mat frame = new Mat(H, W, CvType.CV_8UC3, new Scalar(10, 10, 10));
                frame.submat(sq[1] - 1, sq[1] + 2, sq[0] - 1, sq[0] + 2).setTo(new Scalar(255, 255, 255));
                RoomLight e = RoomLightEstimator.measure(frame, 70, pose);
                frame.release();
                assertThat(e.lamps()).hasSize(1);
                double[] p = RoomLightEstimator.pixelOf(e.lamps().get(0), 70, pose, W, H);
                assertThat(Math.hypot(p[0] - (sq[0] + 0.5), p[1] - (sq[1] + 0.5))).as("at %s", pose).isLessThan(0.01);
            }
        }
    }

    /** The pose convention is PinholeCamera's (the head tracker's): a point 3 m along a pixel's ray projects there. */
    @Test void itSharesThePinholeCamerasPoseConvention() {
        Random random = new Random(24);
        for (CameraPose pose : poses()) {
            PinholeCamera cam = new PinholeCamera(pose, 70, W, H);
            for (int i = 0; i < 20; i++) {
                PixelPoint px = new PixelPoint(random.nextDouble() * W, random.nextDouble() * H);
                Vec lamp = cam.ray(px, false).at(RoomLightEstimator.LAMP_DISTANCE_M);
                double[] p = RoomLightEstimator.pixelOf(new RoomLight.Lamp(lamp.x(), lamp.y(), lamp.z(), 1, 1, 1, 1), 70, pose, W, H);
                PixelPoint q = cam.project(lamp);
                assertThat(Math.hypot(p[0] - q.x(), p[1] - q.y())).as("at %s", pose).isLessThan(0.01);
            }
        }
    }

    @Test void aLampBehindTheCameraOrOutsideItsFrameHasNoPixel() {
        CameraPose left = new CameraPose(-0.45, 0.36, 0.02, -40, -8);
        RoomLight.Lamp behind = new RoomLight.Lamp(0, 0.2, -1, 1, 1, 1, 1);
        RoomLight.Lamp farRight = new RoomLight.Lamp(1, 0, 0.05, 1, 1, 1, 1);   // behind the camera turned left
        RoomLight.Lamp ahead = new RoomLight.Lamp(0.05, 0.1, 1, 1, 1, 1, 1);    // 40 degrees right of its axis: beside its frame
        assertThat(RoomLightEstimator.pixelOf(behind, 70, CameraPose.at(0, 0.17, 0.02), W, H)).isNull();
        assertThat(RoomLightEstimator.pixelOf(farRight, 70, left, W, H)).isNull();
        assertThat(RoomLightEstimator.pixelOf(ahead, 70, left, W, H)).isNull();
        assertThat(RoomLightEstimator.pixelOf(ahead, 70, CameraPose.at(0, 0.17, 0.02), W, H)).as("a camera looking straight out sees it").isNotNull();
        // above a camera tipped down out of its frame, below it in
        RoomLight.Lamp high = new RoomLight.Lamp(0, 1, 1.2, 1, 1, 1, 1);
        assertThat(RoomLightEstimator.pixelOf(high, 60, new CameraPose(0, 0.17, 0.02, 0, -20), W, H)).isNull();
        assertThat(RoomLightEstimator.pixelOf(high, 60, new CameraPose(0, 0.17, 0.02, 0, 20), W, H)).isNotNull();
    }

    /** One camera looking straight out: the mapping the dialog drew with before rigs, to the bit. */
    @Test void aCameraLookingStraightOutIsTodaysMappingExactly() {
        CameraSettings s = CameraSettings.defaults();
        Random random = new Random(21);
        int seen = 0;
        for (int i = 0; i < 500; i++) {
            RoomLight.Lamp lamp = new RoomLight.Lamp(random.nextGaussian() * 0.5, random.nextGaussian() * 0.4, 1, 1, 1, 1, 1);
            double[] before = beforeRigs(lamp, s, W, H);
            double[] now = RoomLightEstimator.pixelOf(lamp, s, W, H);
            double[] posed = RoomLightEstimator.pixelOf(lamp, s.fovDegrees(), CameraPose.at(s.cameraXM(), s.cameraYM(), s.cameraZM()), W, H);
            boolean inFrame = before[0] >= 0 && before[0] <= W && before[1] >= 0 && before[1] <= H;
            if (!inFrame) {
                assertThat(now).isNull();
                continue;
            }
            seen++;
            assertThat(now).isEqualTo(before);
            assertThat(posed).isEqualTo(before);
        }
        assertThat(seen).isGreaterThan(200);
    }

    /** RoomLightEstimator.pixelOf as it was before rigs (issue 21), for a lamp in front of the camera. */
    private static double[] beforeRigs(RoomLight.Lamp lamp, CameraSettings s, int width, int height) {
        double cx = s.cameraXM(), cy = s.cameraYM(), cz = s.cameraZM();
        double dc = lamp.x() * cx + lamp.y() * cy + lamp.z() * cz, c2 = cx * cx + cy * cy + cz * cz;
        double t = dc + Math.sqrt(Math.max(0, dc * dc - c2 + RoomLightEstimator.LAMP_DISTANCE_M * RoomLightEstimator.LAMP_DISTANCE_M));
        double rx = t * lamp.x() - cx, ry = t * lamp.y() - cy, rz = t * lamp.z() - cz;
        double f = (width / 2.0) / Math.tan(Math.toRadians(s.fovDegrees()) / 2);
        return new double[] {width / 2.0 - f * rx / rz, height / 2.0 - f * ry / rz};
    }
}
