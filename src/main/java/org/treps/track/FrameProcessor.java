package org.treps.track;

import java.util.List;
import org.opencv.core.Core;
import org.opencv.core.Mat;
import org.opencv.imgproc.Imgproc;
import org.treps.model.CameraSettings;
import org.treps.model.CameraSettings.Detector;

/**
 * The per-frame pipeline: mirror, grey, equalise, threshold, detect, pick the viewer's face, place the eye point,
 * smooth it and map it to viewer coordinates. Deterministic for a given frame sequence (replays give the same
 * events every run). Used by one thread at a time: the tracker thread, or a test or the CLI directly.
 */
public final class FrameProcessor implements AutoCloseable {
    private CameraSettings settings;
    private FaceDetector detector;
    private final FacePicker picker;
    private final EyeLocator eyes = new EyeLocator();
    private final DistanceEstimator distance = new DistanceEstimator();
    private PoseSmoother smoother;
    private int smootherWidth, smootherHeight;
    private Mat lastColour;

    public FrameProcessor(CameraSettings settings) {
        OpenCv.load();
        this.settings = settings;
        this.detector = createDetector(settings);
        this.picker = new FacePicker();
    }

    public static FaceDetector createDetector(CameraSettings s) {
        return s.detector() == Detector.BLAZEFACE ? new BlazeFaceDetector(BlazeFaceDetector.Model.SHORT_RANGE)
                : s.detector() == Detector.BLAZEFACE_TILED ? new TiledBlazeFaceDetector()
                : s.detector() == Detector.BLAZEFACE_FULL ? new BlazeFaceDetector(BlazeFaceDetector.Model.FULL_RANGE)
                : new CascadeFaceDetector(s.detector(), s.trackingMode(), s.trackingSize());
    }

    public CameraSettings settings() { return settings; }

    /** Applies new settings from the next frame on; the detector is rebuilt only when its own settings changed. */
    public void settings(CameraSettings next) {
        CameraSettings old = settings;
        settings = next;
        if (old.detector() != next.detector() || old.trackingMode() != next.trackingMode() || old.trackingSize() != next.trackingSize()) {
            detector.close();
            detector = createDetector(next);
        }
        if (old.minCutoffHz() != next.minCutoffHz() || old.beta() != next.beta() || old.holdSeconds() != next.holdSeconds()
                || old.easeSeconds() != next.easeSeconds() || old.mirror() != next.mirror()) {
            smoother = null;
            picker.reset();
        } else if (smoother != null && (old.centreX() != next.centreX() || old.centreY() != next.centreY())) {
            smoother.centre(ViewerMapping.centre(next, smootherWidth, smootherHeight));
        }
    }

    /**
     * Forgets the smoothed pose and the face being followed, for frames from a new source with a clock of its own;
     * keeps the detector, whose model is slow to load and costs a few MB of native memory.
     */
    public void reset() {
        smoother = null;
        picker.reset();
    }

    /** A BGR copy of {@code frame} (grey and BGRA frames converted), flipped when {@code mirror}; the caller releases it. */
    static Mat colourOf(Frame frame, boolean mirror) {
        Mat colour = new Mat();
        if (frame.image().channels() == 1) Imgproc.cvtColor(frame.image(), colour, Imgproc.COLOR_GRAY2BGR);
        else if (frame.image().channels() == 4) Imgproc.cvtColor(frame.image(), colour, Imgproc.COLOR_BGRA2BGR);
        else frame.image().copyTo(colour);
        if (mirror) Core.flip(colour, colour, 1);
        return colour;
    }

    /** Processes one frame. The frame is not modified and stays the caller's to close. */
    public TrackingEvent process(Frame frame) {
        CameraSettings s = settings;
        long start = System.nanoTime();
        Mat colour = colourOf(frame, s.mirror());
        Mat gray = prepare(colour, s.threshold());
        List<FaceCandidate> faces = detector.detect(colour, gray);
        double seconds = frame.seconds();
        FaceCandidate face = picker.pick(inRegion(faces, s, colour.cols(), colour.rows()), seconds);
        detector.owner(picker.owner());   // so it keeps following the owner, however small among larger faces
        PixelPoint raw = face == null ? null : eyes.locate(face, gray, s.mirror(), s);
        double metres = distance.update(face == null ? Double.NaN : DistanceEstimator.measure(face, colour.cols(), s), seconds);
        double millis = (System.nanoTime() - start) / 1e6;
        gray.release();
        int w = colour.cols(), h = colour.rows();
        if (smoother == null || w != smootherWidth || h != smootherHeight) {
            smoother = new PoseSmoother(s.minCutoffHz(), s.beta(), s.holdSeconds(), s.easeSeconds(), ViewerMapping.centre(s, w, h));
            smootherWidth = w;
            smootherHeight = h;
        }
        PixelPoint eye = smoother.update(raw, seconds);
        double vx = ViewerMapping.viewerX(eye, s, w, s.mirror()), vy = ViewerMapping.viewerY(eye, s, h);
        keep(colour);
        return new TrackingEvent(frame.index(), frame.timestampNanos(), face != null, smoother.state(),
                face == null ? null : face.box(), raw, eye, vx, vy, vx * s.rotationX(), vy * s.rotationY(),
                face == null ? 0 : face.confidence(), millis, w, h, s.mirror(), metres);
    }

    /** The faces whose centre lies in the settings' region of interest (fractions of the frame as the detector saw it). */
    static List<FaceCandidate> inRegion(List<FaceCandidate> faces, CameraSettings s, int w, int h) {
        if (s.roiLeft() == 0 && s.roiTop() == 0 && s.roiRight() == 1 && s.roiBottom() == 1) return faces;
        return faces.stream().filter(f -> {
            double x = f.box().centreX() / w, y = f.box().centreY() / h;
            return x >= s.roiLeft() && x <= s.roiRight() && y >= s.roiTop() && y <= s.roiBottom();
        }).toList();
    }

    /** Grey, histogram-equalised (evens out webcam exposure), and grey levels below the threshold set to black. */
    static Mat prepare(Mat colour, int threshold) {
        Mat gray = new Mat();
        Imgproc.cvtColor(colour, gray, Imgproc.COLOR_BGR2GRAY);
        Imgproc.equalizeHist(gray, gray);
        if (threshold > 0) Imgproc.threshold(gray, gray, threshold - 1, 0, Imgproc.THRESH_TOZERO);
        return gray;
    }

    private void keep(Mat colour) {
        if (lastColour != null) lastColour.release();
        lastColour = colour;
    }

    /** The last frame as the detector saw it (mirrored if on), as 8-bit BGR; owned by this processor. */
    Mat lastColour() { return lastColour; }

    @Override public void close() {
        detector.close();
        if (lastColour != null) lastColour.release();
        lastColour = null;
    }
}
