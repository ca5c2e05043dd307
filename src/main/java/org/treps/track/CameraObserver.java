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

    /** The faces in {@code frame} (not modified, stays the caller's). */
    public CameraView observe(Frame frame) {
        CameraSettings s = settings;
        long start = System.nanoTime();
        Mat colour = FrameProcessor.colourOf(frame, s.mirror());
        Mat gray = FrameProcessor.prepare(colour, s.threshold());
        int w = colour.cols(), h = colour.rows();
        if (lens == null || lens.width() != w || lens.height() != h) lens = new PinholeCamera(rigCamera.pose(), rigCamera.fovDegrees(), w, h);
        detector.owner(follow);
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
