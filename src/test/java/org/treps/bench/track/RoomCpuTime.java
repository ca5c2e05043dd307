package org.treps.bench.track;

import java.lang.management.ManagementFactory;
import java.lang.management.ThreadMXBean;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.opencv.core.Core;
import org.opencv.core.Mat;
import org.treps.model.CameraSettings;
import org.treps.model.CameraSettings.Detector;
import org.treps.track.Frame;
import org.treps.track.FrameProcessor;
import org.treps.track.ImageSequenceSource;
import org.treps.track.OpenCv;

/**
 * CPU time of the tracking thread per frame (OpenCV on one thread) on the gallery-room replays, default settings,
 * each replay processed in order by a fresh processor (the tiled detector's cost depends on whether it follows a
 * face or searches for one). Reports the mean and the slowest frame. Prints a Markdown table.
 *
 * <pre>java -cp target/test-classes:target/classes:$(cat cp.txt) org.treps.bench.track.RoomCpuTime [rounds [detector,... [replay,...]]]</pre>
 */
public final class RoomCpuTime {
    public static void main(String[] args) throws Exception {
        int rounds = args.length > 0 ? Integer.parseInt(args[0]) : 3;
        OpenCv.load();
        Core.setNumThreads(1);
        ThreadMXBean mx = ManagementFactory.getThreadMXBean();
        System.out.println("| detector | replay | frame to event ms/frame (CPU, mean) | slowest frame ms | max rate on one core |");
        System.out.println("|---|---|---|---|---|");
        String[] detectors = args.length > 1 ? args[1].split(",") : new String[] {"blazeface-tiled", "blazeface-full", "blazeface", "haar"};
        String[] replays = args.length > 2 ? args[2].split(",") : new String[] {"walk_across", "crowd", "leave_return", "busy_walk",
                "busy_still", "busy_leave_return", "busy_portrait", "busy_small_owner"};
        for (String name : detectors) {
            Detector d = Detector.valueOf(name.toUpperCase(Locale.ROOT).replace('-', '_'));
            for (String replay : replays) {
                Path folder = Path.of(RoomCpuTime.class.getResource("/track/" + replay + "/truth.csv").toURI()).getParent();
                List<Mat> frames = new ArrayList<>();
                try (ImageSequenceSource source = new ImageSequenceSource(folder, 30, false)) {
                    for (Frame f = source.next(); f != null; f = source.next()) {
                        frames.add(f.image().clone());
                        f.close();
                    }
                }
                CameraSettings s = CameraSettings.defaults().withDetector(d);
                double total = 0, slowest = 0;
                int n = 0;
                for (int r = 0; r <= rounds; r++) {   // round 0 warms up
                    try (FrameProcessor p = new FrameProcessor(s)) {
                        for (int i = 0; i < frames.size(); i++) {
                            long t0 = mx.getCurrentThreadCpuTime();
                            p.process(new Frame(frames.get(i), i, i * 33_333_333L));
                            double ms = (mx.getCurrentThreadCpuTime() - t0) / 1e6;
                            if (r == 0) continue;
                            total += ms;
                            n++;
                            slowest = Math.max(slowest, ms);
                        }
                    }
                }
                frames.forEach(Mat::release);
                double mean = total / n;
                System.out.printf(Locale.ROOT, "| %s | %s | %.1f | %.1f | %.0f Hz |%n", d.cliName(), replay, mean, slowest, 1000 / mean);
            }
        }
    }
}
