package org.treps.model;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collections;
import java.util.List;
import java.util.StringJoiner;

/**
 * Every head-tracking setting: the 2010 calibration dialog's, plus smoothing, the calibrated centre, the camera's
 * field of view and distance calibration, the region faces are looked for in, and the screen geometry of the
 * off-axis window. Each setting is described once in {@link #SETTINGS} ({@link CameraSetting}: key, range,
 * default, documentation); the properties file, the dialog's form and docs/head-tracking.md's table come from
 * those descriptions. Immutable: the calibration dialog makes a new value per edit and hands it to the tracker.
 */
public final class CameraSettings {
    /** Capture sizes the seed offered. */
    public enum WindowSize {
        W640x480(640, 480), W320x240(320, 240), W160x120(160, 120);

        public final int width, height;

        WindowSize(int width, int height) {
            this.width = width;
            this.height = height;
        }

        /** Parses "320x240". */
        public static WindowSize parse(String text) {
            for (WindowSize s : values())
                if ((s.width + "x" + s.height).equals(text.trim())) return s;
            throw new BadInputException("window size " + text + " is not one of 640x480, 320x240, 160x120");
        }

        @Override public String toString() { return width + "x" + height; }
    }

    /** Face detectors; the cascade names match the files in cascades/, the BlazeFace ones cascades/blazeface/. */
    public enum Detector {
        HAAR, HAAR_ALT2, PROFILE, LBP, BLAZEFACE, BLAZEFACE_FULL, BLAZEFACE_TILED;

        /** MediaPipe's networks, which give eye keypoints and ignore the cascade settings. */
        public boolean isBlazeFace() { return this == BLAZEFACE || this == BLAZEFACE_FULL || this == BLAZEFACE_TILED; }

        /** The command line's name: "haar-alt2", "blazeface-full". */
        public String cliName() { return name().toLowerCase(java.util.Locale.ROOT).replace('_', '-'); }
    }

    /** The seed's cascade flags, kept as a choice; see docs/head-tracking.md for what each does here. */
    public enum TrackingMode { FIND_BIGGEST_OBJECT, SCALE_IMAGE, CANNY_PRUNING, ROUGH_SEARCH }

    /** Between the eyes, or one eye (the viewer's own left or right) for a monocular view. */
    public enum Eye { BETWEEN, LEFT, RIGHT }

    private static final List<CameraSetting<?>> ALL = new ArrayList<>();
    private static final double INF = Double.POSITIVE_INFINITY;

    public static final CameraSetting<Integer> CAMERA_INDEX = integer("cameraIndex", "camera.index", "camera index", 0, INF, 1, 0, "",
            "which V4L2 camera (`/dev/videoN`)");
    public static final CameraSetting<WindowSize> WINDOW_SIZE = add("windowSize", "camera.windowSize", "window size",
            CameraSetting.Kind.WINDOW_SIZE, WindowSize.class, WindowSize.W320x240, 0, false, 0, 0, "",
            "capture size asked of the camera (it may deliver another); the size the 30 Hz target is measured at");
    public static final CameraSetting<Boolean> MIRROR = bool("mirror", "camera.mirror", "mirror", true,
            "flip the image, so the calibration view behaves like a mirror; pixel coordinates are then mirrored");
    public static final CameraSetting<Double> FOV_DEGREES = decimal("fovDegrees", "camera.fovDegrees", "field of view", 10, false, 150, 1, 60, "degrees",
            "the camera's horizontal field of view; turns face sizes into distances and pixels into directions");
    public static final CameraSetting<Detector> DETECTOR = choice("detector", "tracking.detector", "detector", Detector.class, Detector.BLAZEFACE_TILED,
            "the face detector; see the trade-offs below");
    public static final CameraSetting<Integer> TRACKING_SIZE = integer("trackingSize", "tracking.size", "tracking size", 20, INF, 5, 40, "",
            "the smallest face the cascades search for (the seed's sweeping window); their speed control. Ignored by BlazeFace");
    public static final CameraSetting<TrackingMode> TRACKING_MODE = choice("trackingMode", "tracking.mode", "tracking mode", TrackingMode.class,
            TrackingMode.FIND_BIGGEST_OBJECT, "the seed's cascade flags, implemented by TRePS (see below). Ignored by BlazeFace");
    public static final CameraSetting<Integer> THRESHOLD = integer("threshold", "tracking.threshold", "threshold", 0, 255, 5, 0, "",
            "grey levels below it are set to black after equalisation (0 = off), for a dark noisy background. Cascades only");
    public static final CameraSetting<Double> ROI_LEFT = decimal("roiLeft", "tracking.roiLeft", "region left", 0, false, 1, 0.05, 0, "",
            "region of interest, as fractions of the frame: faces whose centre lies outside are ignored");
    public static final CameraSetting<Double> ROI_TOP = decimal("roiTop", "tracking.roiTop", "region top", 0, false, 1, 0.05, 0, "", "");
    public static final CameraSetting<Double> ROI_RIGHT = decimal("roiRight", "tracking.roiRight", "region right", 0, false, 1, 0.05, 1, "", "");
    public static final CameraSetting<Double> ROI_BOTTOM = decimal("roiBottom", "tracking.roiBottom", "region bottom", 0, false, 1, 0.05, 1, "", "");
    public static final CameraSetting<Double> SCALE_FACTOR = decimal("scaleFactor", "eye.scaleFactor", "scale factor", 0, true, 1, 0.05, 1.0, "",
            "the eye window (green in the dialog) is the face box (red) shrunk by this about its centre");
    public static final CameraSetting<Double> EYE_X = decimal("eyeX", "eye.x", "eye x", 0, false, 1, 0.05, 0.5, "",
            "the heuristic eye point across the eye window (0.5 = between the eyes)");
    public static final CameraSetting<Double> EYE_Y = decimal("eyeY", "eye.y", "eye y", 0, false, 1, 0.05, 0.3, "",
            "the heuristic eye point down the eye window (the seed's 0.3; pupils lie nearer 0.375 of a `haar` box)");
    public static final CameraSetting<Eye> EYE = choice("eye", "eye.choice", "eye", Eye.class, Eye.BETWEEN,
            "a monocular view follows one eye: the point moves 0.2 of the eye window towards the viewer's own left or right eye");
    public static final CameraSetting<Boolean> REFINE_EYES = bool("refineEyes", "eye.refine", "refine eyes", true,
            "use real pupils: BlazeFace's eye keypoints, or (cascades) OpenCV's eye cascade inside the upper face; the heuristic when two eyes are not found");
    public static final CameraSetting<Double> ROTATION_X = decimal("rotationX", "painting.rotationX", "painting rotation x", 0, false, 90, 1, 30, "degrees",
            "tilt mode (`--tilt`): how far the canvas turns about its vertical axis at viewer x = ±1");
    public static final CameraSetting<Double> ROTATION_Y = decimal("rotationY", "painting.rotationY", "painting rotation y", 0, false, 90, 1, 20, "degrees",
            "tilt mode: how far it turns about its horizontal axis at viewer y = ±1");
    public static final CameraSetting<Double> MIN_CUTOFF_HZ = decimal("minCutoffHz", "smoothing.minCutoffHz", "smoothing min cutoff", 0, true, 100, 0.1, 0.6, "Hz",
            "One Euro filter: cutoff of a still head (lower = steadier, more lag)");
    public static final CameraSetting<Double> BETA = decimal("beta", "smoothing.beta", "smoothing beta", 0, false, 10, 0.01, 0.02, "",
            "One Euro filter: rise of the cutoff per px/s of head speed (higher = less lag when moving)");
    public static final CameraSetting<Double> HOLD_SECONDS = decimal("holdSeconds", "loss.holdSeconds", "hold time", 0, false, 60, 0.5, 1.0, "s",
            "after the face is lost, keep the last pose this long");
    public static final CameraSetting<Double> EASE_SECONDS = decimal("easeSeconds", "loss.easeSeconds", "ease time", 0, false, 60, 0.5, 1.5, "s",
            "then glide back to the centre over this long");
    public static final CameraSetting<Double> CENTRE_X = decimal("centreX", "calibration.centreX", "centre x", 0, false, 1, 0.01, 0.5, "",
            "tilt mode: where the eye point is, as a fraction of the frame width, when the viewer stands straight on (\"set centre here\")");
    public static final CameraSetting<Double> CENTRE_Y = decimal("centreY", "calibration.centreY", "centre y", 0, false, 1, 0.01, 0.5, "",
            "the same, down the frame height");
    public static final CameraSetting<Double> DISTANCE_SCALE = decimal("distanceScale", "calibration.distanceScale", "distance scale", 0.1, false, 10, 0.01, 1.0, "",
            "multiplies the estimated distance; \"calibrate distance\" in the dialog sets it from a visitor standing at a known distance");
    public static final CameraSetting<Double> SCREEN_WIDTH_M = decimal("screenWidthM", "screen.widthM", "screen width", 0.1, false, 20, 0.01, 0.53, "m",
            "window mode: the width of the picture on the screen (0.53 m: a 24\" 16:9 monitor)");
    public static final CameraSetting<Double> CAMERA_X_M = decimal("cameraXM", "screen.cameraXM", "camera x", -10, false, 10, 0.01, 0, "m",
            "window mode: the camera's lens right of the screen centre (negative: left)");
    public static final CameraSetting<Double> CAMERA_Y_M = decimal("cameraYM", "screen.cameraYM", "camera y", -10, false, 10, 0.01, 0.165, "m",
            "window mode: the lens above the screen centre (0.165 m: on top of a 24\" monitor's bezel)");
    public static final CameraSetting<Double> CAMERA_Z_M = decimal("cameraZM", "screen.cameraZM", "camera z", -2, false, 2, 0.01, 0.02, "m",
            "window mode: the lens in front of the screen plane, towards the viewer");

    public static final CameraSetting<Double> CAMERA_YAW_DEGREES = decimal("cameraYawDegrees", "camera.yawDegrees", "camera yaw", -80, false, 80, 1, 0, "degrees",
            "window mode and several cameras: how far the camera is turned about the vertical towards the screen's right (+x) from looking straight out");
    public static final CameraSetting<Double> CAMERA_PITCH_DEGREES = decimal("cameraPitchDegrees", "camera.pitchDegrees", "camera pitch", -80, false, 80, 1, 0, "degrees",
            "how far it is tipped up (negative: down) from looking straight out");

    /** Every setting, in the dialog's order. */
    public static final List<CameraSetting<?>> SETTINGS = Collections.unmodifiableList(ALL);

    private final Object[] values;

    private CameraSettings(Object[] values) {
        this.values = values;
        for (CameraSetting<?> s : ALL) s.check(values[s.index()]);
        if (!(roiLeft() < roiRight() && roiTop() < roiBottom()))
            throw new BadInputException("camera settings: the region of interest must have left < right and top < bottom (was "
                    + roiLeft() + ".." + roiRight() + " x " + roiTop() + ".." + roiBottom() + ")");
    }

    /** Every setting at its default: tiled BlazeFace with its eye keypoints, a 60° camera on top of a 24" screen. */
    public static CameraSettings defaults() {
        Object[] v = new Object[ALL.size()];
        for (CameraSetting<?> s : ALL) v[s.index()] = s.defaultValue();
        return new CameraSettings(v);
    }

    public <T> T get(CameraSetting<T> s) { return s.type().cast(values[s.index()]); }

    /** A copy with one setting changed; a BadInputException when the value is out of its range. */
    public CameraSettings with(CameraSetting<?> s, Object value) {
        Object[] v = values.clone();
        v[s.index()] = s.check(value);
        return new CameraSettings(v);
    }

    public int cameraIndex() { return get(CAMERA_INDEX); }
    public WindowSize windowSize() { return get(WINDOW_SIZE); }
    public boolean mirror() { return get(MIRROR); }
    public double fovDegrees() { return get(FOV_DEGREES); }
    public Detector detector() { return get(DETECTOR); }
    public int trackingSize() { return get(TRACKING_SIZE); }
    public TrackingMode trackingMode() { return get(TRACKING_MODE); }
    public int threshold() { return get(THRESHOLD); }
    public double roiLeft() { return get(ROI_LEFT); }
    public double roiTop() { return get(ROI_TOP); }
    public double roiRight() { return get(ROI_RIGHT); }
    public double roiBottom() { return get(ROI_BOTTOM); }
    public double scaleFactor() { return get(SCALE_FACTOR); }
    public double eyeX() { return get(EYE_X); }
    public double eyeY() { return get(EYE_Y); }
    public Eye eye() { return get(EYE); }
    public boolean refineEyes() { return get(REFINE_EYES); }
    public double rotationX() { return get(ROTATION_X); }
    public double rotationY() { return get(ROTATION_Y); }
    public double minCutoffHz() { return get(MIN_CUTOFF_HZ); }
    public double beta() { return get(BETA); }
    public double holdSeconds() { return get(HOLD_SECONDS); }
    public double easeSeconds() { return get(EASE_SECONDS); }
    public double centreX() { return get(CENTRE_X); }
    public double centreY() { return get(CENTRE_Y); }
    public double distanceScale() { return get(DISTANCE_SCALE); }
    public double screenWidthM() { return get(SCREEN_WIDTH_M); }
    public double cameraXM() { return get(CAMERA_X_M); }
    public double cameraYM() { return get(CAMERA_Y_M); }
    public double cameraZM() { return get(CAMERA_Z_M); }
    public double cameraYawDegrees() { return get(CAMERA_YAW_DEGREES); }
    public double cameraPitchDegrees() { return get(CAMERA_PITCH_DEGREES); }

    // conveniences for the settings changed together or most often
    public CameraSettings withCameraIndex(int v) { return with(CAMERA_INDEX, v); }
    public CameraSettings withWindowSize(WindowSize v) { return with(WINDOW_SIZE, v); }
    public CameraSettings withTrackingSize(int v) { return with(TRACKING_SIZE, v); }
    public CameraSettings withDetector(Detector v) { return with(DETECTOR, v); }
    public CameraSettings withTrackingMode(TrackingMode v) { return with(TRACKING_MODE, v); }
    public CameraSettings withThreshold(int v) { return with(THRESHOLD, v); }
    public CameraSettings withScaleFactor(double v) { return with(SCALE_FACTOR, v); }
    public CameraSettings withEye(Eye v) { return with(EYE, v); }
    public CameraSettings withRefineEyes(boolean v) { return with(REFINE_EYES, v); }
    public CameraSettings withMirror(boolean v) { return with(MIRROR, v); }
    public CameraSettings withEyePosition(double x, double y) { return with(EYE_X, x).with(EYE_Y, y); }
    public CameraSettings withRotation(double x, double y) { return with(ROTATION_X, x).with(ROTATION_Y, y); }
    public CameraSettings withSmoothing(double minCutoff, double b) { return with(MIN_CUTOFF_HZ, minCutoff).with(BETA, b); }
    public CameraSettings withLossTiming(double hold, double ease) { return with(HOLD_SECONDS, hold).with(EASE_SECONDS, ease); }
    public CameraSettings withCentre(double x, double y) { return with(CENTRE_X, x).with(CENTRE_Y, y); }

    /** The region faces are looked for in, as fractions of the frame (left, top, right, bottom). */
    public CameraSettings withRegion(double left, double top, double right, double bottom) {
        Object[] v = values.clone();
        v[ROI_LEFT.index()] = ROI_LEFT.check(left);
        v[ROI_TOP.index()] = ROI_TOP.check(top);
        v[ROI_RIGHT.index()] = ROI_RIGHT.check(right);
        v[ROI_BOTTOM.index()] = ROI_BOTTOM.check(bottom);
        return new CameraSettings(v);
    }

    /** The settings table of docs/head-tracking.md, one row per setting (CameraSettingsDocsTest keeps the doc in step). */
    public static String markdownTable() {
        StringBuilder sb = new StringBuilder("| setting | properties key | range | default | what it does |\n|---|---|---|---|---|\n");
        for (CameraSetting<?> s : ALL)
            sb.append("| ").append(s.what()).append(" | `").append(s.key()).append("` | ").append(s.range()).append(" | ")
                    .append(s.format(s.defaultValue())).append(" | ").append(s.doc().isEmpty() ? "(as above)" : s.doc()).append(" |\n");
        return sb.toString();
    }

    @Override public boolean equals(Object o) { return o instanceof CameraSettings c && Arrays.equals(values, c.values); }

    @Override public int hashCode() { return Arrays.hashCode(values); }

    @Override public String toString() {
        StringJoiner j = new StringJoiner(", ", "CameraSettings[", "]");
        for (CameraSetting<?> s : ALL) j.add(s.name() + "=" + values[s.index()]);
        return j.toString();
    }

    private static <T> CameraSetting<T> add(String name, String key, String what, CameraSetting.Kind kind, Class<T> type, T def,
                                            double min, boolean minOpen, double max, double step, String unit, String doc) {
        CameraSetting<T> s = new CameraSetting<>(ALL.size(), name, key, what, kind, type, def, min, minOpen, max, step, unit, doc);
        ALL.add(s);
        return s;
    }

    private static CameraSetting<Integer> integer(String name, String key, String what, int min, double max, int step, int def, String unit, String doc) {
        return add(name, key, what, CameraSetting.Kind.INT, Integer.class, def, min, false, max, step, unit, doc);
    }

    private static CameraSetting<Double> decimal(String name, String key, String what, double min, boolean minOpen, double max, double step,
                                                 double def, String unit, String doc) {
        return add(name, key, what, CameraSetting.Kind.DOUBLE, Double.class, def, min, minOpen, max, step, unit, doc);
    }

    private static CameraSetting<Boolean> bool(String name, String key, String what, boolean def, String doc) {
        return add(name, key, what, CameraSetting.Kind.BOOLEAN, Boolean.class, def, 0, false, 1, 1, "", doc);
    }

    private static <E extends Enum<E>> CameraSetting<E> choice(String name, String key, String what, Class<E> type, E def, String doc) {
        return add(name, key, what, CameraSetting.Kind.ENUM, type, def, 0, false, 0, 0, "", doc);
    }
}
