package org.treps.track;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import org.opencv.core.Core;
import org.opencv.core.Mat;
import org.opencv.core.Scalar;
import org.opencv.core.Size;
import org.opencv.dnn.Dnn;
import org.opencv.dnn.Net;
import org.opencv.imgproc.Imgproc;

/**
 * MediaPipe's BlazeFace (cascades/blazeface/), short or full range, run with OpenCV's TFLite importer. The frame
 * is letterboxed to a square, scaled to the model's input (128 or 192 px) RGB in -1..1; the network scores fixed
 * anchors and regresses a box and six keypoints per anchor (the first two are the eyes). Decoding follows
 * MediaPipe's tflite_tensors_to_detections_calculator; overlapping boxes are merged by score-weighted averaging.
 */
public final class BlazeFaceDetector implements FaceDetector {
    /**
     * One of MediaPipe's two BlazeFace models and its SSD anchor layout (ssd_anchors_calculator options of
     * face_detection_short_range_common.pbtxt and face_detection_full_range_common.pbtxt).
     *
     * @param interpolated whether each cell has a second, interpolated-scale anchor
     */
    public enum Model {
        /** 128x128 input, 896 anchors: faces within about 2 m of the camera. */
        SHORT_RANGE("blazeface/face_detection_short_range.tflite", 128, new int[] {8, 16, 16, 16}, true),
        /** 192x192 input, one anchor per 4 px cell (2304): faces up to about 5 m away. */
        FULL_RANGE("blazeface/face_detection_full_range.tflite", 192, new int[] {4}, false);

        final String file;
        final int input;
        final int[] strides;
        final boolean interpolated;

        Model(String file, int input, int[] strides, boolean interpolated) {
            this.file = file;
            this.input = input;
            this.strides = strides;
            this.interpolated = interpolated;
        }
    }

    static final float MIN_SCORE = 0.5f;
    private static final double RAW_SCORE_LIMIT = 80;
    private static final double MERGE_IOU = 0.3;
    /** The second look covers this many face widths. */
    static final double ZOOM = 2.5;
    private final Model model;
    private final int input;
    private final float[][] anchors;
    private final Net net;
    private final List<String> outputs;

    public BlazeFaceDetector() { this(Model.SHORT_RANGE); }

    public BlazeFaceDetector(Model model) {
        OpenCv.load();
        this.model = model;
        this.input = model.input;
        this.anchors = anchors(model);
        net = OpenCv.readTfLite(ModelFiles.extract(model.file).toString());
        if (net.empty()) throw new IllegalStateException("OpenCV could not load the BlazeFace model");
        net.setPreferableBackend(Dnn.DNN_BACKEND_OPENCV);
        net.setPreferableTarget(Dnn.DNN_TARGET_CPU);
        outputs = net.getUnconnectedOutLayersNames();
    }

    @Override public List<FaceCandidate> detect(Mat colour, Mat prepared) {
        List<FaceCandidate> faces = run(colour, 0, 0, colour.cols(), colour.rows());
        List<FaceCandidate> refined = new ArrayList<>();
        for (FaceCandidate f : faces) refined.add(refined(colour, f));
        return refined;
    }

    /** One look at the whole frame, without the second look (for measurements). */
    List<FaceCandidate> detectWhole(Mat colour) { return run(colour, 0, 0, colour.cols(), colour.rows()); }

    /**
     * The network sees the whole frame at 128x128, where a face across the room is 15-25 px and its eye keypoints
     * wobble by a pixel there (several in the frame). A second look at a square of {@link #ZOOM} face widths
     * around a small face gives it 40+ px and steadier keypoints.
     */
    FaceCandidate refined(Mat colour, FaceCandidate face) {
        Box b = face.box();
        double side = Math.max(b.width(), b.height()) * ZOOM;
        if (side > 0.8 * Math.max(colour.cols(), colour.rows())) return face;
        int x0 = (int) Math.round(b.centreX() - side / 2), y0 = (int) Math.round(b.centreY() - side / 2), n = (int) Math.round(side);
        List<FaceCandidate> again = run(colour, x0, y0, n, n);
        return again.stream().filter(f -> FacePicker.plausible(b, f.box()))
                .max(Comparator.comparingDouble(FaceCandidate::confidence)).orElse(face);
    }

    /** Detects in the square-padded region x0, y0, w, h of the frame (it may reach outside; outside is black). */
    List<FaceCandidate> run(Mat colour, int x0, int y0, int w, int h) { return run(colour, x0, y0, w, h, MIN_SCORE); }

    /** The same with a score threshold of its own: a scan may take weak candidates that a closer look then confirms. */
    List<FaceCandidate> run(Mat colour, int x0, int y0, int w, int h, double minScore) {
        int side = Math.max(w, h);
        int padX = (side - w) / 2, padY = (side - h) / 2;
        // the square covers frame columns [left, left + side) and rows [top, top + side)
        int left = x0 - padX, top = y0 - padY;
        int cx0 = Math.max(0, left), cy0 = Math.max(0, top);
        int cx1 = Math.min(colour.cols(), left + side), cy1 = Math.min(colour.rows(), top + side);
        if (cx1 <= cx0 || cy1 <= cy0) return List.of();
        Mat inside = colour.submat(cy0, cy1, cx0, cx1);
        Mat square = new Mat();
        Core.copyMakeBorder(inside, square, cy0 - top, top + side - cy1, cx0 - left, left + side - cx1,
                Core.BORDER_CONSTANT, new Scalar(0, 0, 0));
        inside.release();
        Mat blob = Dnn.blobFromImage(square, 1 / 127.5, new Size(input, input), new Scalar(127.5, 127.5, 127.5), true, false);
        square.release();
        net.setInput(blob);
        List<Mat> out = new ArrayList<>();
        net.forward(out, outputs);
        blob.release();
        Mat boxes = null, scores = null;
        for (Mat m : out) {
            if (m.total() == anchors.length * 16L) boxes = m;
            else if (m.total() == anchors.length) scores = m;
        }
        if (boxes == null || scores == null)
            throw new IllegalStateException("BlazeFace model gave unexpected outputs " + out.stream().map(Mat::size).toList());
        float[] b = new float[anchors.length * 16];
        float[] s = new float[anchors.length];
        boxes.reshape(1, 1).get(0, 0, b);
        scores.reshape(1, 1).get(0, 0, s);
        out.forEach(Mat::release);
        return merge(decode(b, s, anchors, input, minScore), side, -left, -top);
    }

    /** Raw detections in 0..1 of the letterboxed square: {score, cx, cy, w, h, eye1x, eye1y, eye2x, eye2y}. */
    static List<double[]> decode(float[] b, float[] s, float[][] anchors, int input, double minScore) {
        List<double[]> found = new ArrayList<>();
        for (int i = 0; i < anchors.length; i++) {
            double raw = Math.max(-RAW_SCORE_LIMIT, Math.min(RAW_SCORE_LIMIT, s[i]));
            double score = 1 / (1 + Math.exp(-raw));
            if (score < minScore) continue;
            int o = i * 16;
            float ax = anchors[i][0], ay = anchors[i][1];
            double w = b[o + 2] / input, h = b[o + 3] / input;
            if (!(w > 0 && h > 0)) continue;
            found.add(new double[] {score, b[o] / input + ax, b[o + 1] / input + ay, w, h,
                    b[o + 4] / input + ax, b[o + 5] / input + ay, b[o + 6] / input + ax, b[o + 7] / input + ay});
        }
        return found;
    }

    /** Blends overlapping detections, weighted by score (MediaPipe's weighted non-maximum suppression). */
    private static List<FaceCandidate> merge(List<double[]> raw, int side, int padX, int padY) {
        raw.sort(Comparator.comparingDouble((double[] d) -> d[0]).reversed());
        List<FaceCandidate> faces = new ArrayList<>();
        boolean[] used = new boolean[raw.size()];
        for (int i = 0; i < raw.size(); i++) {
            if (used[i]) continue;
            double[] sum = new double[9];
            double weight = 0;
            for (int j = i; j < raw.size(); j++) {
                if (used[j] || iou(raw.get(i), raw.get(j)) < MERGE_IOU) continue;
                used[j] = true;
                double[] d = raw.get(j);
                for (int k = 1; k < 9; k++) sum[k] += d[k] * d[0];
                weight += d[0];
            }
            double[] m = new double[9];
            for (int k = 1; k < 9; k++) m[k] = sum[k] / weight;
            Box box = new Box((m[1] - m[3] / 2) * side - padX, (m[2] - m[4] / 2) * side - padY, m[3] * side, m[4] * side);
            PixelPoint e1 = new PixelPoint(m[5] * side - padX, m[6] * side - padY);
            PixelPoint e2 = new PixelPoint(m[7] * side - padX, m[8] * side - padY);
            boolean firstIsLeft = e1.x() <= e2.x();
            faces.add(new FaceCandidate(box, raw.get(i)[0], firstIsLeft ? e1 : e2, firstIsLeft ? e2 : e1));
        }
        return faces;
    }

    private static double iou(double[] a, double[] b) {
        double ix = Math.min(a[1] + a[3] / 2, b[1] + b[3] / 2) - Math.max(a[1] - a[3] / 2, b[1] - b[3] / 2);
        double iy = Math.min(a[2] + a[4] / 2, b[2] + b[4] / 2) - Math.max(a[2] - a[4] / 2, b[2] - b[4] / 2);
        if (ix <= 0 || iy <= 0) return 0;
        double inter = ix * iy;
        return inter / (a[3] * a[4] + b[3] * b[4] - inter);
    }

    /** MediaPipe's SSD anchor centres: short range 2 then 6 anchors per cell (strides 8, 16), full range 1 (stride 4). */
    static float[][] anchors(Model model) {
        int[] strides = model.strides;
        List<float[]> list = new ArrayList<>();
        int layer = 0;
        while (layer < strides.length) {
            int last = layer, repeats = 0;
            while (last < strides.length && strides[last] == strides[layer]) {
                repeats += model.interpolated ? 2 : 1; // aspect ratio 1.0, plus the interpolated scale when used
                last++;
            }
            int cells = model.input / strides[layer];
            for (int y = 0; y < cells; y++)
                for (int x = 0; x < cells; x++)
                    for (int r = 0; r < repeats; r++)
                        list.add(new float[] {(x + 0.5f) / cells, (y + 0.5f) / cells});
            layer = last;
        }
        return list.toArray(new float[0][]);
    }

    @Override public void close() {}
}
