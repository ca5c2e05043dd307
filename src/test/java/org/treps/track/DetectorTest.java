package org.treps.track;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.data.Offset.offset;

import java.util.Comparator;
import java.util.List;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.opencv.core.Core;
import org.opencv.core.Mat;
import org.opencv.imgcodecs.Imgcodecs;
import org.opencv.imgproc.Imgproc;
import org.treps.model.CameraSettings.Detector;
import org.treps.model.CameraSettings.TrackingMode;

class DetectorTest {
    private static Mat frame;

    @BeforeAll
    static void load() {
        OpenCv.load();
        frame = Imgcodecs.imread(new Replay("still").folder.resolve("0000.png").toString(), Imgcodecs.IMREAD_COLOR);
    }

    private static Mat flipped(Mat m) {
        Mat f = new Mat();
        Core.flip(m, f, 1);
        return f;
    }

    @Test
    void blazeFaceAnchorsFollowMediaPipesLayout() {
        float[][] a = BlazeFaceDetector.anchors(BlazeFaceDetector.Model.SHORT_RANGE);
        assertThat(a).hasNumberOfRows(896);
        assertThat(a[0]).containsExactly(0.5f / 16, 0.5f / 16);
        assertThat(a[1]).containsExactly(0.5f / 16, 0.5f / 16); // two anchors per cell on the stride-8 layer
        assertThat(a[2]).containsExactly(1.5f / 16, 0.5f / 16);
        assertThat(a[512]).containsExactly(0.5f / 8, 0.5f / 8); // then six per cell on the stride-16 layers
        assertThat(a[517]).containsExactly(0.5f / 8, 0.5f / 8);
        assertThat(a[518]).containsExactly(1.5f / 8, 0.5f / 8);
        assertThat(a[895]).containsExactly(7.5f / 8, 7.5f / 8);
        // the full-range model: one anchor per 4 px cell of its 192x192 input
        float[][] full = BlazeFaceDetector.anchors(BlazeFaceDetector.Model.FULL_RANGE);
        assertThat(full).hasNumberOfRows(48 * 48);
        assertThat(full[1]).containsExactly(1.5f / 48, 0.5f / 48);
        assertThat(full[48]).containsExactly(0.5f / 48, 1.5f / 48);
    }

    @Test
    void blazeFaceSeesAMirroredFaceMirrored() {
        try (BlazeFaceDetector d = new BlazeFaceDetector()) {
            FaceCandidate a = d.detect(frame, null).get(0), b = d.detect(flipped(frame), null).get(0);
            // the network is not exactly symmetric: a few pixels on a 64 px face
            Box m = b.box().mirrored(frame.cols());
            assertThat(m.x()).isCloseTo(a.box().x(), offset(3.0));
            assertThat(m.y()).isCloseTo(a.box().y(), offset(3.0));
            assertThat(m.width()).isCloseTo(a.box().width(), offset(3.0));
            // the image-left eye of the mirror image is the image-right eye of the original
            assertThat(b.imageLeftEye().mirrored(frame.cols()).distance(a.imageRightEye())).isLessThan(2.0);
            assertThat(a.confidence()).isBetween(0.5, 1.0);
            assertThat(a.imageLeftEye().x()).isLessThan(a.imageRightEye().x());
        }
    }

    @Test
    void profileCascadeSearchesBothWaysSoItIsExactlySymmetric() {
        CascadeFaceDetector d = new CascadeFaceDetector(Detector.PROFILE, TrackingMode.FIND_BIGGEST_OBJECT, 20);
        Mat gray = FrameProcessor.prepare(frame, 0);
        List<Box> a = sorted(d.detect(frame, gray));
        List<Box> b = sorted(d.detect(flipped(frame), flipped(gray)).stream()
                .map(f -> new FaceCandidate(f.box().mirrored(frame.cols()), 0, null, null)).toList());
        assertThat(a).isNotEmpty().isEqualTo(b);
    }

    @Test
    void cannyPruningKeepsTheFaceAndRoughSearchStillFindsIt() {
        Mat gray = FrameProcessor.prepare(frame, 0);
        double eyeX = new Replay("still").truth.get(0).eye().x();   // frame 0: the head stepping in, right of its place
        for (TrackingMode mode : TrackingMode.values()) {
            List<FaceCandidate> faces = new CascadeFaceDetector(Detector.HAAR, mode, 24).detect(frame, gray);
            assertThat(faces).as(mode.name()).anyMatch(f -> Math.abs(f.box().centreX() - eyeX) < 10);
        }
    }

    @Test
    void thresholdBlacksOutDarkPixelsOnly() {
        Mat plain = FrameProcessor.prepare(frame, 0), cut = FrameProcessor.prepare(frame, 100);
        byte[] p = new byte[(int) plain.total()], c = new byte[(int) cut.total()];
        plain.get(0, 0, p);
        cut.get(0, 0, c);
        for (int i = 0; i < p.length; i++) {
            int v = p[i] & 0xFF;
            assertThat(c[i] & 0xFF).isEqualTo(v < 100 ? 0 : v);
        }
        // equalisation spreads the grey levels over the whole range
        Core.MinMaxLocResult mm = Core.minMaxLoc(plain);
        assertThat(mm.maxVal - mm.minVal).isGreaterThan(240);
        assertThat(frame.channels()).isEqualTo(3);
        Mat g = new Mat();
        Imgproc.cvtColor(frame, g, Imgproc.COLOR_BGR2GRAY);
        assertThat(g.size()).isEqualTo(plain.size());
    }

    private static List<Box> sorted(List<FaceCandidate> faces) {
        return faces.stream().map(FaceCandidate::box).sorted(Comparator.comparingDouble(Box::x).thenComparingDouble(Box::y)
                .thenComparingDouble(Box::width)).toList();
    }
}
