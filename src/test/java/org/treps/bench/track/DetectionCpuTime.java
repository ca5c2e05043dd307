package org.treps.bench.track;

import java.lang.management.ManagementFactory;
import java.lang.management.ThreadMXBean;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.opencv.core.Core;
import org.opencv.core.Mat;
import org.opencv.core.Size;
import org.opencv.imgproc.Imgproc;
import org.treps.model.CameraSettings;
import org.treps.model.CameraSettings.Detector;
import org.treps.model.CameraSettings.WindowSize;
import org.treps.track.FaceDetector;
import org.treps.track.Frame;
import org.treps.track.FrameProcessor;
import org.treps.track.ImageSequenceSource;
import org.treps.track.OpenCv;

/**
 * The same work as {@link DetectionBenchmark}, timed as CPU time of the calling thread with OpenCV on one thread.
 * On a shared machine wall-clock JMH scores swell with other people's load; the thread's CPU time is what one core
 * spends per frame whatever else runs. Prints a Markdown table.
 *
 * <pre>java -cp target/test-classes:target/classes:$(cat cp.txt) org.treps.bench.track.DetectionCpuTime [rounds]</pre>
 */
public final class DetectionCpuTime {
    public static void main(String[] args) throws Exception {
        int rounds = args.length > 0 ? Integer.parseInt(args[0]) : 3;
        OpenCv.load();
        Core.setNumThreads(1);
        ThreadMXBean mx = ManagementFactory.getThreadMXBean();
        Path folder = Path.of(DetectionCpuTime.class.getResource("/track/moving/truth.csv").toURI()).getParent();
        System.out.println("| detector | window | eye point | detect ms/frame (CPU) | frame to event ms/frame (CPU) | max rate on one core |");
        System.out.println("|---|---|---|---|---|---|");
        List<CameraSettings> runs = new ArrayList<>();
        for (Detector d : new Detector[] {Detector.HAAR, Detector.HAAR_ALT2, Detector.LBP, Detector.BLAZEFACE})
            for (WindowSize size : WindowSize.values())
                runs.add(CameraSettings.defaults().withMirror(true).withDetector(d).withWindowSize(size)
                        .withTrackingSize(Math.max(20, 40 * size.width / 320)));
        // what eye refinement adds at the usual window size
        for (Detector d : new Detector[] {Detector.HAAR, Detector.LBP, Detector.BLAZEFACE})
            runs.add(CameraSettings.defaults().withMirror(true).withDetector(d).withRefineEyes(true));
        for (CameraSettings s : runs) {
            {
                Detector d = s.detector();
                WindowSize size = s.windowSize();
                List<Mat> colour = new ArrayList<>(), gray = new ArrayList<>();
                try (ImageSequenceSource source = new ImageSequenceSource(folder, 30, false)) {
                    for (Frame f = source.next(); f != null; f = source.next()) {
                        Mat c = new Mat();
                        Imgproc.cvtColor(f.image(), c, Imgproc.COLOR_GRAY2BGR);
                        Imgproc.resize(c, c, new Size(size.width, size.height), 0, 0, Imgproc.INTER_AREA);
                        Mat g = new Mat();
                        Imgproc.cvtColor(c, g, Imgproc.COLOR_BGR2GRAY);
                        Imgproc.equalizeHist(g, g);
                        colour.add(c);
                        gray.add(g);
                        f.close();
                    }
                }
                double detect, whole;
                try (FaceDetector faces = FrameProcessor.createDetector(s); FrameProcessor processor = new FrameProcessor(s)) {
                    for (int i = 0; i < colour.size(); i++) faces.detect(colour.get(i), gray.get(i)); // warm up
                    long t0 = mx.getCurrentThreadCpuTime();
                    for (int r = 0; r < rounds; r++)
                        for (int i = 0; i < colour.size(); i++) faces.detect(colour.get(i), gray.get(i));
                    detect = (mx.getCurrentThreadCpuTime() - t0) / 1e6 / (rounds * colour.size());
                    int n = 0;
                    for (int i = 0; i < colour.size(); i++) processor.process(new Frame(colour.get(i), n, n++ * 33_333_333L));
                    long t1 = mx.getCurrentThreadCpuTime();
                    for (int r = 0; r < rounds; r++)
                        for (int i = 0; i < colour.size(); i++) processor.process(new Frame(colour.get(i), n, n++ * 33_333_333L));
                    whole = (mx.getCurrentThreadCpuTime() - t1) / 1e6 / (rounds * colour.size());
                }
                colour.forEach(Mat::release);
                gray.forEach(Mat::release);
                String eye = !s.refineEyes() ? "box" : d.isBlazeFace() ? "keypoints" : "eye cascade";
                System.out.printf(Locale.ROOT, "| %s | %s | %s | %.1f | %.1f | %.0f Hz |%n", d.name().toLowerCase(Locale.ROOT).replace('_', '-'),
                        size, eye, detect, whole, 1000 / whole);
            }
        }
    }
}
