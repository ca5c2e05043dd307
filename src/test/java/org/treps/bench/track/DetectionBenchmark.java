package org.treps.bench.track;

import java.net.URISyntaxException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Level;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Param;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.TearDown;
import org.opencv.core.Core;
import org.opencv.core.Mat;
import org.opencv.core.Size;
import org.opencv.imgproc.Imgproc;
import org.treps.model.CameraSettings;
import org.treps.model.CameraSettings.Detector;
import org.treps.model.CameraSettings.WindowSize;
import org.treps.track.FaceCandidate;
import org.treps.track.FaceDetector;
import org.treps.track.Frame;
import org.treps.track.FrameProcessor;
import org.treps.track.ImageSequenceSource;
import org.treps.track.OpenCv;
import org.treps.track.TrackingEvent;

/**
 * Detection time per frame for each detector at each window size, and the whole frame-to-event pipeline
 * (mirror, prepare, detect, pick, eye point, smoothing, event). OpenCV runs on one thread, as the target
 * (30 Hz at 320x240 on one core) asks. Frames: the "moving" replay, scaled to the window size.
 * The tracking size scales with the window (40 px at 320x240), i.e. the same viewer distance at every size.
 */
@State(Scope.Thread)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
public class DetectionBenchmark {
    @Param({"HAAR", "HAAR_ALT2", "LBP", "BLAZEFACE"}) public Detector detector;
    @Param({"W640x480", "W320x240", "W160x120"}) public WindowSize size;

    private final List<Mat> colour = new ArrayList<>(), prepared = new ArrayList<>();
    private final List<Frame> frames = new ArrayList<>();
    private FaceDetector faces;
    private FrameProcessor processor;
    private int next;

    @Setup(Level.Trial)
    public void setUp() throws URISyntaxException {
        OpenCv.load();
        Core.setNumThreads(1);
        Path folder = Path.of(DetectionBenchmark.class.getResource("/track/moving/truth.csv").toURI()).getParent();
        CameraSettings s = CameraSettings.defaults().withMirror(true).withDetector(detector).withWindowSize(size)
                .withTrackingSize(Math.max(20, 40 * size.width / 320));
        try (ImageSequenceSource source = new ImageSequenceSource(folder, 30, false)) {
            for (Frame f = source.next(); f != null; f = source.next()) {
                Mat c = new Mat();
                Imgproc.cvtColor(f.image(), c, Imgproc.COLOR_GRAY2BGR);
                Imgproc.resize(c, c, new Size(size.width, size.height), 0, 0, Imgproc.INTER_AREA);
                Mat g = new Mat();
                Imgproc.cvtColor(c, g, Imgproc.COLOR_BGR2GRAY);
                Imgproc.equalizeHist(g, g);
                colour.add(c);
                prepared.add(g);
                frames.add(new Frame(c, f.index(), f.timestampNanos()));
                f.close();
            }
        }
        faces = FrameProcessor.createDetector(s);
        processor = new FrameProcessor(s);
    }

    @Benchmark
    public List<FaceCandidate> detect() {
        int i = next++ % colour.size();
        return faces.detect(colour.get(i), prepared.get(i));
    }

    @Benchmark
    public TrackingEvent frameToEvent() {
        // timestamps keep rising across laps so the smoother sees a continuous 30 Hz stream
        int lap = next / frames.size(), i = next++ % frames.size();
        Frame f = frames.get(i);
        return processor.process(new Frame(f.image(), f.index(), f.timestampNanos() + lap * 2_000_000_000L));
    }

    @TearDown(Level.Trial)
    public void tearDown() {
        faces.close();
        processor.close();
        colour.forEach(Mat::release);
        prepared.forEach(Mat::release);
    }
}
