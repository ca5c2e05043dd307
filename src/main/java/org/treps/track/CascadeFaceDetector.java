package org.treps.track;

import java.util.ArrayList;
import java.util.List;
import org.opencv.core.Core;
import org.opencv.core.Mat;
import org.opencv.core.MatOfInt;
import org.opencv.core.MatOfRect;
import org.opencv.core.Rect;
import org.opencv.core.Size;
import org.opencv.imgproc.Imgproc;
import org.opencv.objdetect.CascadeClassifier;
import org.treps.model.CameraSettings.Detector;
import org.treps.model.CameraSettings.TrackingMode;

/**
 * A Viola-Jones cascade from cascades/. OpenCV 4 ignores the old detection flags, so the seed's tracking modes
 * are implemented here: ROUGH_SEARCH takes coarser scale steps and accepts fewer neighbours (faster, jumpier);
 * CANNY_PRUNING drops boxes whose edge density is unlike a face's; the largest face is chosen by FacePicker.
 */
public final class CascadeFaceDetector implements FaceDetector {
    private final CascadeClassifier cascade;
    private final boolean bothProfiles;
    private final int minSize;
    private final double scaleStep;
    private final int minNeighbours;
    private final boolean cannyPruning;

    /**
     * @param minSize smallest face searched for, in frame pixels (the tracking size); the speed control
     */
    public CascadeFaceDetector(Detector detector, TrackingMode mode, int minSize) {
        OpenCv.load();
        String file = switch (detector) {
            case HAAR -> "haarcascade_frontalface_default.xml";
            case HAAR_ALT2 -> "haarcascade_frontalface_alt2.xml";
            case PROFILE -> "haarcascade_profileface.xml";
            case LBP -> "lbpcascade_frontalface_improved.xml";
            case BLAZEFACE, BLAZEFACE_FULL, BLAZEFACE_TILED -> throw new IllegalArgumentException("BlazeFace is not a cascade; use BlazeFaceDetector");
        };
        cascade = load(file);
        bothProfiles = detector == Detector.PROFILE;
        this.minSize = minSize;
        boolean rough = mode == TrackingMode.ROUGH_SEARCH;
        scaleStep = rough ? 1.2 : 1.1;
        minNeighbours = rough ? 2 : 3;
        cannyPruning = mode == TrackingMode.CANNY_PRUNING;
    }

    static CascadeClassifier load(String file) {
        CascadeClassifier c = new CascadeClassifier(ModelFiles.extract(file).toString());
        if (c.empty()) throw new IllegalStateException("OpenCV could not load cascade " + file);
        return c;
    }

    @Override public List<FaceCandidate> detect(Mat colour, Mat prepared) {
        List<FaceCandidate> faces = new ArrayList<>();
        search(prepared, false, faces);
        if (bothProfiles) {
            // the profile cascade knows faces turned one way only; the flipped frame finds the other side
            Mat flipped = new Mat();
            Core.flip(prepared, flipped, 1);
            search(flipped, true, faces);
            flipped.release();
        }
        if (cannyPruning) faces.removeIf(f -> !faceLikeEdges(prepared, f.box()));
        return faces;
    }

    private void search(Mat gray, boolean flipped, List<FaceCandidate> out) {
        MatOfRect found = new MatOfRect();
        MatOfInt neighbours = new MatOfInt();
        int side = Math.max(20, Math.min(minSize, Math.min(gray.cols(), gray.rows())));
        cascade.detectMultiScale2(gray, found, neighbours, scaleStep, minNeighbours, 0, new Size(side, side), new Size());
        Rect[] rects = found.empty() ? new Rect[0] : found.toArray();
        int[] counts = neighbours.empty() ? new int[0] : neighbours.toArray();
        for (int i = 0; i < rects.length; i++) {
            Rect r = rects[i];
            Box box = new Box(r.x, r.y, r.width, r.height);
            if (flipped) box = box.mirrored(gray.cols());
            double confidence = 1 - Math.exp(-(i < counts.length ? counts[i] : minNeighbours) / 10.0);
            out.add(new FaceCandidate(box, confidence, null, null));
        }
        found.release();
        neighbours.release();
    }

    /** A face has eyes, brows and a mouth: some edges, but not the clutter of a bookshelf or a brick wall. */
    private static boolean faceLikeEdges(Mat gray, Box b) {
        Rect r = new Rect((int) b.x(), (int) b.y(), (int) b.width(), (int) b.height());
        Mat roi = gray.submat(r);
        Mat edges = new Mat();
        Imgproc.Canny(roi, edges, 60, 140);
        double density = Core.countNonZero(edges) / (double) (r.width * r.height);
        edges.release();
        roi.release();
        return density >= 0.02 && density <= 0.30;
    }

    @Override public void close() {}
}
