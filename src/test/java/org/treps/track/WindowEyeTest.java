package org.treps.track;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import org.junit.jupiter.api.Test;
import org.treps.model.CameraSettings;
import org.treps.track.WindowEye.Point;
import org.treps.track.WindowEye.Vec;

class WindowEyeTest {
    private static final CameraSettings S = CameraSettings.defaults();
    private static final double W = 0.53, H = 0.30;

    @Test
    void anEyeStraightInFrontOfTheCentreIsAtTheWindowsMiddle() {
        Vec[] c = WindowEye.centredWindow(W, H);
        Point p = WindowEye.inWindow(new Vec(0, 0, 0.8), c[0], c[1], c[2]);
        assertThat(p.x()).isCloseTo(0.5, within(1e-12));
        assertThat(p.y()).isCloseTo(0.5 * H / W, within(1e-12));
        assertThat(p.z()).isCloseTo(0.8 / W, within(1e-12));
    }

    @Test
    void theCornersAndEdgesMapToTheWindowsOwn() {
        Vec[] c = WindowEye.centredWindow(W, H);
        // an eye in front of the top-left corner is at (0, 0); of the bottom-right at (1, aspect)
        assertThat(WindowEye.inWindow(new Vec(-W / 2, H / 2, 1), c[0], c[1], c[2])).isEqualTo(new Point(0, 0, 1 / W));
        Point br = WindowEye.inWindow(new Vec(W / 2, -H / 2, 2), c[0], c[1], c[2]);
        assertThat(br.x()).isCloseTo(1, within(1e-12));
        assertThat(br.y()).isCloseTo(H / W, within(1e-12));
    }

    @Test
    void aTurnedWindowUsesItsOwnAxes() {
        // Kooima's general case: a window turned 90 degrees about y, facing +x; its right vector is -z
        Vec pa = new Vec(0, -0.5, 0.5), pb = new Vec(0, -0.5, -0.5), pc = new Vec(0, 0.5, 0.5);
        Point p = WindowEye.inWindow(new Vec(2, 0.25, 0.1), pa, pb, pc);
        assertThat(p.x()).isCloseTo(0.4, within(1e-12));   // 0.1 m towards the window's left edge (at z = 0.5)
        assertThat(p.y()).isCloseTo(0.25, within(1e-12));  // 0.25 above the centre: a quarter of the way down
        assertThat(p.z()).isCloseTo(2, within(1e-12));
    }

    @Test
    void thePixelsBecomeMetresThroughTheFieldOfView() {
        // 60 degrees across 320 px: f = 160 / tan 30 = 277.1 px; an eye at the frame centre is on the camera's axis
        CameraSettings s = S.with(CameraSettings.CAMERA_X_M, 0.0).with(CameraSettings.CAMERA_Y_M, 0.2).with(CameraSettings.CAMERA_Z_M, 0.0);
        Vec onAxis = WindowEye.eyeInScreen(new PixelPoint(160, 120), 1.5, 320, 240, true, s);
        assertThat(onAxis).isEqualTo(new Vec(0, 0.2, 1.5));
        double f = 160 / Math.tan(Math.toRadians(30));
        // at the frame's right edge, 160 px off the axis: tan 30 * z to the side; the mirrored view's right is the visitor's right
        Vec right = WindowEye.eyeInScreen(new PixelPoint(320, 120), 1.5, 320, 240, true, s);
        assertThat(right.x()).isCloseTo(Math.tan(Math.toRadians(30)) * 1.5, within(1e-12));
        assertThat(WindowEye.eyeInScreen(new PixelPoint(320, 120), 1.5, 320, 240, false, s).x()).isCloseTo(-right.x(), within(1e-12));
        // lower in the frame is lower in the room, twice as far is twice as far to the side
        assertThat(WindowEye.eyeInScreen(new PixelPoint(160, 120 + f * 0.1), 1.0, 320, 240, true, s).y()).isCloseTo(0.1, within(1e-12));
        assertThat(WindowEye.eyeInScreen(new PixelPoint(200, 120), 3, 320, 240, true, s).x())
                .isCloseTo(2 * WindowEye.eyeInScreen(new PixelPoint(200, 120), 1.5, 320, 240, true, s).x(), within(1e-12));
    }

    @Test
    void aVisitorLevelWithTheCameraAboveTheScreenSeesThroughTheWindowsTopEdge() {
        // the default camera sits 0.165 m above the screen centre: an eye on the camera's axis is above the window centre
        TrackingEvent e = new TrackingEvent(0, 0, true, TrackState.TRACKING, null, null, new PixelPoint(160, 120), 0, 0, 0, 0, 1, 0,
                320, 240, true, 1.0);
        Point p = WindowEye.of(e, S, H / W);
        assertThat(p.x()).isCloseTo(0.5 + S.cameraXM() / W, within(1e-12));
        assertThat(p.y()).isCloseTo((H / 2 - S.cameraYM()) / W, within(1e-12));
        assertThat(p.z()).isCloseTo((1.0 + S.cameraZM()) / W, within(1e-12));
        assertThat(WindowEye.of(TrackingEvent.idle(), S, H / W)).as("no distance before a face").isNull();
    }
}
