package org.treps.track;

import org.opencv.core.Mat;
import org.opencv.core.MatOfRect;
import org.opencv.core.Rect;
import org.opencv.core.Size;
import org.opencv.imgproc.Imgproc;
import org.opencv.objdetect.CascadeClassifier;
import org.treps.model.CameraSettings;
import org.treps.model.CameraSettings.Eye;

/**
 * The eye point of a face: the seed's heuristic (a point at eyeX, eyeY of the eye window, which is the face box
 * shrunk by the scale factor), or, when asked and found, the pupils from the detector or the eye cascade.
 * Not thread-safe.
 */
public final class EyeLocator {
    /** How far one eye sits from the middle of the eye window, as a fraction of its width (about a face's). */
    static final double EYE_OFFSET = 0.2;
    /** Faces narrower than this are enlarged before the eye search. */
    static final double EYE_SEARCH_FACE_PX = 120;
    private CascadeClassifier eyeCascade;

    /** The eye window drawn green in the calibration dialog. */
    public static Box eyeWindow(Box face, CameraSettings s) {
        return face.scaled(s.scaleFactor());
    }

    /**
     * @param gray     the prepared frame the face was found in, for the eye cascade. Not modified.
     * @param mirrored whether that frame is mirrored, which decides which image side is the viewer's left eye
     */
    public PixelPoint locate(FaceCandidate face, Mat gray, boolean mirrored, CameraSettings s) {
        if (s.refineEyes()) {
            FaceCandidate withEyes = face.hasEyes() ? face : findEyes(face, gray);
            if (withEyes.hasEyes()) return choose(withEyes.imageLeftEye(), withEyes.imageRightEye(), mirrored, s.eye());
        }
        Box window = eyeWindow(face.box(), s);
        double dx = switch (s.eye()) {
            case BETWEEN -> 0;
            case LEFT -> mirrored ? -EYE_OFFSET : EYE_OFFSET;
            case RIGHT -> mirrored ? EYE_OFFSET : -EYE_OFFSET;
        };
        return window.at(s.eyeX() + dx, s.eyeY());
    }

    private static PixelPoint choose(PixelPoint imageLeft, PixelPoint imageRight, boolean mirrored, Eye eye) {
        // in a mirror your left eye is on your left; a camera's own view swaps them
        return switch (eye) {
            case BETWEEN -> imageLeft.towards(imageRight, 0.5);
            case LEFT -> mirrored ? imageLeft : imageRight;
            case RIGHT -> mirrored ? imageRight : imageLeft;
        };
    }

    /** Runs the eye cascade on the upper part of the face; needs two eyes side by side to trust it. */
    FaceCandidate findEyes(FaceCandidate face, Mat gray) {
        if (eyeCascade == null) eyeCascade = CascadeFaceDetector.load("haarcascade_eye.xml");
        Box b = face.box();
        int x = clamp((int) b.x(), gray.cols()), y = clamp((int) b.y(), gray.rows());
        int w = Math.min((int) b.width(), gray.cols() - x), h = Math.min((int) (b.height() * 0.6), gray.rows() - y);
        if (w < 20 || h < 12) return face;
        Mat upper = gray.submat(new Rect(x, y, w, h));
        // the eye cascade's window is 20 px: a face under ~120 px is enlarged so its eyes reach that size
        double zoom = Math.max(1, EYE_SEARCH_FACE_PX / w);
        Mat search = upper;
        if (zoom > 1) {
            search = new Mat();
            Imgproc.resize(upper, search, new Size(Math.round(w * zoom), Math.round(h * zoom)), 0, 0, Imgproc.INTER_LINEAR);
        }
        MatOfRect found = new MatOfRect();
        int sw = search.cols();
        eyeCascade.detectMultiScale(search, found, 1.1, 3, 0, new Size(sw / 8.0, sw / 8.0), new Size(sw / 2.0, sw / 2.0));
        Rect[] eyes = found.empty() ? new Rect[0] : found.toArray();
        found.release();
        if (search != upper) search.release();
        upper.release();
        PixelPoint left = null, right = null;
        for (Rect e : eyes) {
            PixelPoint c = new PixelPoint(x + (e.x + e.width / 2.0) / zoom, y + (e.y + e.height / 2.0) / zoom);
            boolean onLeft = c.x() < b.centreX();
            if (onLeft && (left == null || c.y() < left.y())) left = c;
            if (!onLeft && (right == null || c.y() < right.y())) right = c;
        }
        if (left == null || right == null || Math.abs(left.y() - right.y()) > 0.25 * b.height()) return face;
        return new FaceCandidate(b, face.confidence(), left, right);
    }

    private static int clamp(int v, int size) { return Math.max(0, Math.min(v, size - 1)); }
}
