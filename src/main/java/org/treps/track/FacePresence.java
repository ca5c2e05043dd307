package org.treps.track;

import java.util.List;
import org.opencv.core.Mat;
import org.opencv.core.Scalar;
import org.opencv.core.Size;
import org.opencv.dnn.Dnn;
import org.opencv.dnn.Net;
import org.opencv.imgproc.Imgproc;

/**
 * Asks MediaPipe's face mesh (cascades/facemesh/) whether a BlazeFace box holds a face. The mesh sees the box at
 * 192x192, 1.5 box widths across, turned so the eyes are level (as MediaPipe crops for it), and besides its 468
 * landmarks scores the presence of a face. BlazeFace keeps a patch of a busy photograph at 0.5-0.7, as high as a far
 * visitor; the mesh, a second and larger network looking closer, tells them apart (docs/decisions/kiosk-faces-verified.md).
 * Not thread-safe.
 */
final class FacePresence implements AutoCloseable {
    static final int INPUT = 192;
    /** The crop around the box, in box widths (MediaPipe's face landmark ROI scale). */
    static final double CROP = 1.5;
    private final Net net;
    private final String presenceOutput;

    FacePresence() {
        OpenCv.load();
        net = OpenCv.readTfLite(ModelFiles.extract("facemesh/face_landmark.tflite").toString());
        if (net.empty()) throw new IllegalStateException("OpenCV could not load the face mesh model");
        net.setPreferableBackend(Dnn.DNN_BACKEND_OPENCV);
        net.setPreferableTarget(Dnn.DNN_TARGET_CPU);
        List<String> outputs = net.getUnconnectedOutLayersNames();
        // two outputs: 1404 landmark values and the single presence logit
        String presence = null;
        for (String name : outputs) {
            if (name.equals("conv2d_30")) presence = name;
        }
        if (presence == null) throw new IllegalStateException("face mesh model has no presence output among " + outputs);
        presenceOutput = presence;
    }

    /** Probability 0..1 that {@code face} (a box in {@code colour}, 8-bit BGR, not modified) holds a face. */
    double of(Mat colour, FaceCandidate face) {
        Box b = face.box();
        double angle = 0;
        if (face.hasEyes()) {
            angle = Math.toDegrees(Math.atan2(face.imageRightEye().y() - face.imageLeftEye().y(),
                    face.imageRightEye().x() - face.imageLeftEye().x()));
        }
        double scale = INPUT / (CROP * Math.max(b.width(), b.height()));
        Mat m = Imgproc.getRotationMatrix2D(new org.opencv.core.Point(b.centreX(), b.centreY()), angle, scale);
        // then move the box centre to the middle of the input
        m.put(0, 2, m.get(0, 2)[0] + INPUT / 2.0 - b.centreX());
        m.put(1, 2, m.get(1, 2)[0] + INPUT / 2.0 - b.centreY());
        Mat crop = new Mat();
        Imgproc.warpAffine(colour, crop, m, new Size(INPUT, INPUT), Imgproc.INTER_LINEAR, org.opencv.core.Core.BORDER_CONSTANT, new Scalar(0, 0, 0));
        m.release();
        Mat blob = Dnn.blobFromImage(crop, 1 / 255.0, new Size(INPUT, INPUT), new Scalar(0, 0, 0), true, false);
        crop.release();
        net.setInput(blob);
        Mat out = net.forward(presenceOutput);
        blob.release();
        double logit = out.get(new int[] {0, 0, 0, 0})[0];
        out.release();
        return 1 / (1 + Math.exp(-Math.max(-80, Math.min(80, logit))));
    }

    @Override public void close() {}
}
