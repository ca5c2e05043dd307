package org.treps.model;

/**
 * Every head-tracking setting of the 2010 calibration dialog, plus smoothing and the calibrated centre.
 * Immutable: the calibration dialog makes a new value per edit and hands it to the tracker.
 *
 * @param cameraIndex    V4L2 camera index, 0 for the first camera
 * @param windowSize     capture size asked of the camera (and used for replays larger than it)
 * @param trackingSize   smallest face searched for, in pixels of the capture window (the seed's "tracking size", at least 20)
 * @param detector       which face detector runs on each frame
 * @param trackingMode   the seed's cascade flags; OpenCV 4 ignores them, so TRePS implements their meaning itself
 * @param threshold      0..255: grey levels below it are set to black before detection (0 = off)
 * @param scaleFactor    (0..1]: the eye window is the face box shrunk by this factor about its centre
 * @param eyeX           0..1: eye point across the eye window (0.5 = between the eyes)
 * @param eyeY           0..1: eye point down the eye window (0.3 = the seed's heuristic)
 * @param eye            which eye the point follows, for a monocular view
 * @param refineEyes     run OpenCV's eye cascade inside the face box and use the pupils it finds
 * @param mirror         mirror the camera image, so moving left moves the image left as in a mirror
 * @param rotationX      0..90 degrees: how far the canvas turns about its vertical axis at viewer x = +-1
 * @param rotationY      0..90 degrees: how far the canvas turns about its horizontal axis at viewer y = +-1
 * @param minCutoffHz    One Euro filter: cutoff frequency of a still head (lower = steadier, more lag)
 * @param beta           One Euro filter: how fast the cutoff rises with speed (higher = less lag when moving)
 * @param holdSeconds    after the face is lost, keep the last pose this long
 * @param easeSeconds    then ease back to the centre over this long
 * @param centreX        calibrated centre, 0..1 of the frame width (in the mirrored view when mirror is on)
 * @param centreY        calibrated centre, 0..1 of the frame height
 */
public record CameraSettings(int cameraIndex, WindowSize windowSize, int trackingSize, Detector detector,
                             TrackingMode trackingMode, int threshold, double scaleFactor, double eyeX, double eyeY,
                             Eye eye, boolean refineEyes, boolean mirror, double rotationX, double rotationY,
                             double minCutoffHz, double beta, double holdSeconds, double easeSeconds,
                             double centreX, double centreY) {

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

    /** Face detectors; the cascade names match the files in cascades/. */
    public enum Detector { HAAR, HAAR_ALT2, PROFILE, LBP, BLAZEFACE }

    /** The seed's cascade flags, kept as a choice; see docs/head-tracking.md for what each does here. */
    public enum TrackingMode { FIND_BIGGEST_OBJECT, SCALE_IMAGE, CANNY_PRUNING, ROUGH_SEARCH }

    /** Between the eyes, or one eye (the viewer's own left or right) for a monocular view. */
    public enum Eye { BETWEEN, LEFT, RIGHT }

    public CameraSettings {
        if (cameraIndex < 0) throw bad("camera index", cameraIndex, "0 or more");
        if (windowSize == null || detector == null || trackingMode == null || eye == null)
            throw new BadInputException("camera settings: window size, detector, tracking mode and eye must be set");
        if (trackingSize < 20) throw bad("tracking size", trackingSize, "at least 20");
        if (threshold < 0 || threshold > 255) throw bad("threshold", threshold, "0..255");
        if (!(scaleFactor > 0 && scaleFactor <= 1)) throw bad("scale factor", scaleFactor, "more than 0 and at most 1");
        if (!(eyeX >= 0 && eyeX <= 1)) throw bad("eye x", eyeX, "0..1");
        if (!(eyeY >= 0 && eyeY <= 1)) throw bad("eye y", eyeY, "0..1");
        if (!(rotationX >= 0 && rotationX <= 90)) throw bad("painting rotation x", rotationX, "0..90 degrees");
        if (!(rotationY >= 0 && rotationY <= 90)) throw bad("painting rotation y", rotationY, "0..90 degrees");
        if (!(minCutoffHz > 0 && minCutoffHz <= 100)) throw bad("smoothing min cutoff", minCutoffHz, "more than 0 and at most 100 Hz");
        if (!(beta >= 0 && beta <= 10)) throw bad("smoothing beta", beta, "0..10");
        if (!(holdSeconds >= 0 && holdSeconds <= 60)) throw bad("hold time", holdSeconds, "0..60 s");
        if (!(easeSeconds >= 0 && easeSeconds <= 60)) throw bad("ease time", easeSeconds, "0..60 s");
        if (!(centreX >= 0 && centreX <= 1)) throw bad("centre x", centreX, "0..1");
        if (!(centreY >= 0 && centreY <= 1)) throw bad("centre y", centreY, "0..1");
    }

    /** The seed's defaults, with a steady but quick One Euro filter for a 30 Hz webcam. */
    public static CameraSettings defaults() {
        return new CameraSettings(0, WindowSize.W320x240, 40, Detector.HAAR, TrackingMode.FIND_BIGGEST_OBJECT, 0,
                1.0, 0.5, 0.3, Eye.BETWEEN, false, true, 30, 20, 0.6, 0.02, 1.0, 1.5, 0.5, 0.5);
    }

    public CameraSettings withCameraIndex(int v) { return new CameraSettings(v, windowSize, trackingSize, detector, trackingMode, threshold, scaleFactor, eyeX, eyeY, eye, refineEyes, mirror, rotationX, rotationY, minCutoffHz, beta, holdSeconds, easeSeconds, centreX, centreY); }
    public CameraSettings withWindowSize(WindowSize v) { return new CameraSettings(cameraIndex, v, trackingSize, detector, trackingMode, threshold, scaleFactor, eyeX, eyeY, eye, refineEyes, mirror, rotationX, rotationY, minCutoffHz, beta, holdSeconds, easeSeconds, centreX, centreY); }
    public CameraSettings withTrackingSize(int v) { return new CameraSettings(cameraIndex, windowSize, v, detector, trackingMode, threshold, scaleFactor, eyeX, eyeY, eye, refineEyes, mirror, rotationX, rotationY, minCutoffHz, beta, holdSeconds, easeSeconds, centreX, centreY); }
    public CameraSettings withDetector(Detector v) { return new CameraSettings(cameraIndex, windowSize, trackingSize, v, trackingMode, threshold, scaleFactor, eyeX, eyeY, eye, refineEyes, mirror, rotationX, rotationY, minCutoffHz, beta, holdSeconds, easeSeconds, centreX, centreY); }
    public CameraSettings withTrackingMode(TrackingMode v) { return new CameraSettings(cameraIndex, windowSize, trackingSize, detector, v, threshold, scaleFactor, eyeX, eyeY, eye, refineEyes, mirror, rotationX, rotationY, minCutoffHz, beta, holdSeconds, easeSeconds, centreX, centreY); }
    public CameraSettings withThreshold(int v) { return new CameraSettings(cameraIndex, windowSize, trackingSize, detector, trackingMode, v, scaleFactor, eyeX, eyeY, eye, refineEyes, mirror, rotationX, rotationY, minCutoffHz, beta, holdSeconds, easeSeconds, centreX, centreY); }
    public CameraSettings withScaleFactor(double v) { return new CameraSettings(cameraIndex, windowSize, trackingSize, detector, trackingMode, threshold, v, eyeX, eyeY, eye, refineEyes, mirror, rotationX, rotationY, minCutoffHz, beta, holdSeconds, easeSeconds, centreX, centreY); }
    public CameraSettings withEyePosition(double x, double y) { return new CameraSettings(cameraIndex, windowSize, trackingSize, detector, trackingMode, threshold, scaleFactor, x, y, eye, refineEyes, mirror, rotationX, rotationY, minCutoffHz, beta, holdSeconds, easeSeconds, centreX, centreY); }
    public CameraSettings withEye(Eye v) { return new CameraSettings(cameraIndex, windowSize, trackingSize, detector, trackingMode, threshold, scaleFactor, eyeX, eyeY, v, refineEyes, mirror, rotationX, rotationY, minCutoffHz, beta, holdSeconds, easeSeconds, centreX, centreY); }
    public CameraSettings withRefineEyes(boolean v) { return new CameraSettings(cameraIndex, windowSize, trackingSize, detector, trackingMode, threshold, scaleFactor, eyeX, eyeY, eye, v, mirror, rotationX, rotationY, minCutoffHz, beta, holdSeconds, easeSeconds, centreX, centreY); }
    public CameraSettings withMirror(boolean v) { return new CameraSettings(cameraIndex, windowSize, trackingSize, detector, trackingMode, threshold, scaleFactor, eyeX, eyeY, eye, refineEyes, v, rotationX, rotationY, minCutoffHz, beta, holdSeconds, easeSeconds, centreX, centreY); }
    public CameraSettings withRotation(double x, double y) { return new CameraSettings(cameraIndex, windowSize, trackingSize, detector, trackingMode, threshold, scaleFactor, eyeX, eyeY, eye, refineEyes, mirror, x, y, minCutoffHz, beta, holdSeconds, easeSeconds, centreX, centreY); }
    public CameraSettings withSmoothing(double minCutoff, double b) { return new CameraSettings(cameraIndex, windowSize, trackingSize, detector, trackingMode, threshold, scaleFactor, eyeX, eyeY, eye, refineEyes, mirror, rotationX, rotationY, minCutoff, b, holdSeconds, easeSeconds, centreX, centreY); }
    public CameraSettings withLossTiming(double hold, double ease) { return new CameraSettings(cameraIndex, windowSize, trackingSize, detector, trackingMode, threshold, scaleFactor, eyeX, eyeY, eye, refineEyes, mirror, rotationX, rotationY, minCutoffHz, beta, hold, ease, centreX, centreY); }
    public CameraSettings withCentre(double x, double y) { return new CameraSettings(cameraIndex, windowSize, trackingSize, detector, trackingMode, threshold, scaleFactor, eyeX, eyeY, eye, refineEyes, mirror, rotationX, rotationY, minCutoffHz, beta, holdSeconds, easeSeconds, x, y); }

    private static BadInputException bad(String what, double value, String range) {
        String v = value == Math.rint(value) && Math.abs(value) < 1e9 ? Long.toString((long) value) : Double.toString(value);
        return new BadInputException("camera settings: " + what + " " + v + " is out of range (" + range + ")");
    }
}
