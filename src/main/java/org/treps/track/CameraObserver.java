package org.treps.track;

import java.util.ArrayList;
import java.util.List;
import org.opencv.core.Mat;
import org.treps.model.CameraSettings;
import org.treps.model.RigCamera;

/**
 * One camera of several: finds every face in a frame and turns each into a {@link Sighting} (a ray in the screen
 * frame and a face-size depth). It does not choose an owner: with several cameras the ownership rules apply to the
 * fused visitors ({@link VisitorFusion}), not to one camera's faces. Used by one thread at a time.
 */
public final class CameraObserver implements AutoCloseable {
    private final int camera;
    private final RigCamera rigCamera;
    private CameraSettings settings;
    private FaceDetector detector;
    private final EyeLocator eyes = new EyeLocator();
    private PinholeCamera lens;
    private volatile Box follow;
    private volatile VisitorFusion.Expected expected;

    /** @param settings the shared tracking settings; this camera's index, calibration and pose come from {@code rigCamera} */
    public CameraObserver(int camera, RigCamera rigCamera, CameraSettings settings) {
        OpenCv.load();
        this.camera = camera;
        this.rigCamera = rigCamera;
        this.settings = rigCamera.applyTo(settings);
        this.detector = FrameProcessor.createDetector(this.settings);
    }

    public int camera() { return camera; }

    public RigCamera rigCamera() { return rigCamera; }

    /** This camera's settings: the shared ones with its own index, calibration and pose. */
    public CameraSettings settings() { return settings; }

    /** New shared settings from the next frame on (this camera's own calibration and pose stay). */
    public void settings(CameraSettings shared) {
        CameraSettings next = rigCamera.applyTo(shared);
        if (next.detector() != settings.detector() || next.trackingMode() != settings.trackingMode() || next.trackingSize() != settings.trackingSize()) {
            detector.close();
            detector = FrameProcessor.createDetector(next);
        }
        settings = next;
    }

    /** The box of the fused owner in this camera's last frame, or null: the tiled detector keeps looking there. Any thread. */
    public void follow(Box box) { follow = box; }

    /**
     * Where the fused owner is expected in this camera's next frame while it does not see them, or null: the detector
     * looks at the box their eye and face scale project to. Any thread.
     */
    public void expect(VisitorFusion.Expected e) { expected = e; }

    /**
     * The face box {@code e} projects to in a frame this lens sees (mirrored when {@code mirrored}), or null when the eye
     * is not in it: the eye keypoints' spacing at the eye's depth (63 mm times the face's scale), a BlazeFace box
     * {@value #BOX_PER_EYE_SPACING} spacings wide with the eyes a quarter of its width above its centre.
     */
    static Box expectedBox(VisitorFusion.Expected e, PinholeCamera lens, boolean mirrored) {
        if (e == null) return null;
        PixelPoint p = lens.project(e.eye());
        if (p == null || p.x() < 0 || p.y() < 0 || p.x() >= lens.width() || p.y() >= lens.height()) return null;
        double x = mirrored ? lens.width() - p.x() : p.x();
        double w = BOX_PER_EYE_SPACING * lens.focalPixels() * DistanceEstimator.EYE_SPACING_M * e.faceScale() / lens.depth(e.eye());
        return new Box(x - w / 2, p.y() + w / 4 - w / 2, w, w);
    }

    /** A BlazeFace box is this many eye-keypoint spacings wide (the arc replay's faces: 2.2-2.3). */
    static final double BOX_PER_EYE_SPACING = 2.25;

    /** The faces in {@code frame} (not modified, stays the caller's). */
    public CameraView observe(Frame frame) {
        CameraSettings s = settings;
        long start = System.nanoTime();
        Mat colour = FrameProcessor.colourOf(frame, s.mirror());
        Mat gray = FrameProcessor.prepare(colour, s.threshold());
        int w = colour.cols(), h = colour.rows();
        if (lens == null || lens.width() != w || lens.height() != h) lens = new PinholeCamera(rigCamera.pose(), rigCamera.fovDegrees(), w, h);
        detector.owner(follow);
        detector.expect(expectedBox(expected, lens, s.mirror()));
        List<FaceCandidate> faces = FrameProcessor.inRegion(detector.detect(colour, gray), s, w, h);
        List<Sighting> out = new ArrayList<>(faces.size());
        for (FaceCandidate f : faces) {
            PixelPoint eye = eyes.locate(f, gray, s.mirror(), s);
            out.add(new Sighting(camera, lens, lens.ray(eye, s.mirror()), DistanceEstimator.measure(f, w, s), eye, f.box()));
        }
        gray.release();
        colour.release();
        return new CameraView(camera, frame.index(), frame.timestampNanos(), out, (System.nanoTime() - start) / 1e6);
    }

    @Override public void close() { detector.close(); }
}
