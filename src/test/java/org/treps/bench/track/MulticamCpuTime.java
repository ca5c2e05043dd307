package org.treps.bench.track;

import java.lang.management.ManagementFactory;
import java.lang.management.ThreadMXBean;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import org.opencv.core.Core;
import org.opencv.core.Mat;
import org.treps.model.CameraRig;
import org.treps.model.CameraSettings;
import org.treps.model.RigCamera;
import org.treps.track.CameraObserver;
import org.treps.track.CameraSettingsFile;
import org.treps.track.CameraView;
import org.treps.track.Frame;
import org.treps.track.FusedTracker;
import org.treps.track.ImageSequenceSource;
import org.treps.track.OpenCv;
import org.treps.track.VisitorFusion;

/**
 * The several-camera tracker's cost on the three-camera arc replay (src/test/resources/track/multicam_arc, 320x240),
 * with the rig's settings, for two cameras (centre and right) and three:
 * <ol>
 * <li>CPU time per frame of each camera's detection (one OpenCV thread, thread CPU time, frames decoded first) and of
 *     the fusion, over every frame of the replay after a warm-up pass;</li>
 * <li>the real thing: {@link FusedTracker} with a thread per camera, each replay paced at 30 fps as a camera delivers
 *     it, and the rate at which each camera's frames were fused (a camera that falls behind skips frames).</li>
 * </ol>
 * <pre>java -cp target/test-classes:target/classes:$(cat cp.txt) org.treps.bench.track.MulticamCpuTime [rounds]</pre>
 */
public final class MulticamCpuTime {
    public static void main(String[] args) throws Exception {
        int rounds = args.length > 0 ? Integer.parseInt(args[0]) : 2;
        OpenCv.load();
        Core.setNumThreads(1);
        Path folder = Path.of(MulticamCpuTime.class.getResource("/track/multicam_arc/truth.csv").toURI()).getParent();
        CameraRig rig = CameraSettingsFile.loadRig(folder.resolve("rig.properties"));
        CameraSettings s = CameraSettingsFile.load(folder.resolve("rig.properties"));
        System.out.println("| cameras | detection ms/frame per camera (CPU, mean) | slowest camera's mean | fusion ms/moment | all cameras ms/moment | "
                + "paced at 30 fps: frames fused per second, each camera |");
        System.out.println("|---|---|---|---|---|---|");
        for (int[] which : new int[][] {{0, 2}, {0, 1, 2}}) {
            List<List<Mat>> frames = new ArrayList<>();
            List<RigCamera> cams = new ArrayList<>();
            for (int k : which) {
                cams.add(rig.get(k));
                List<Mat> f = new ArrayList<>();
                try (ImageSequenceSource src = new ImageSequenceSource(folder.resolve("cam" + k), 30, false)) {
                    for (Frame fr = src.next(); fr != null; fr = src.next()) {
                        f.add(fr.image().clone());
                        fr.close();
                    }
                }
                frames.add(f);
            }
            CameraRig sub = new CameraRig(cams);
            ThreadMXBean mx = ManagementFactory.getThreadMXBean();
            double[] cpu = new double[which.length];
            double fusionCpu = 0;
            int moments = 0;
            for (int r = 0; r <= rounds; r++) {   // round 0 warms up
                List<CameraObserver> obs = new ArrayList<>();
                for (int i = 0; i < which.length; i++) obs.add(new CameraObserver(i, sub.get(i), s));
                VisitorFusion fusion = new VisitorFusion(s);
                int n = frames.get(0).size();
                for (int j = 0; j < n; j++) {
                    List<CameraView> views = new ArrayList<>();
                    for (int i = 0; i < which.length; i++) {
                        long t0 = mx.getCurrentThreadCpuTime();
                        obs.get(i).follow(fusion.ownerBox(i));
                        views.add(obs.get(i).observe(new Frame(frames.get(i).get(j), j, Math.round(j * 1e9 / 30))));
                        if (r > 0) cpu[i] += (mx.getCurrentThreadCpuTime() - t0) / 1e6;
                    }
                    long t0 = mx.getCurrentThreadCpuTime();
                    fusion.update(views);
                    if (r > 0) {
                        fusionCpu += (mx.getCurrentThreadCpuTime() - t0) / 1e6;
                        moments++;
                    }
                }
                for (CameraObserver o : obs) o.close();
            }
            StringBuilder per = new StringBuilder();
            double total = fusionCpu / moments, slowest = 0;
            for (int i = 0; i < which.length; i++) {
                double m = cpu[i] / moments;
                per.append(i == 0 ? "" : ", ").append(String.format("cam%d %.1f", which[i], m));
                total += m;
                slowest = Math.max(slowest, m);
            }
            System.out.printf("| %d | %s | %.1f | %.3f | %.1f | %s |%n", which.length, per, slowest, fusionCpu / moments, total, paced(folder, which, sub, s));
        }
    }

    /** Each camera's frames fused per second when the replays are paced at 30 fps, a thread per camera. */
    private static String paced(Path folder, int[] which, CameraRig rig, CameraSettings s) throws InterruptedException {
        List<Path> replays = new ArrayList<>();
        for (int k : which) replays.add(folder.resolve("cam" + k));
        Map<String, Integer> frames = new java.util.concurrent.ConcurrentSkipListMap<>();
        CountDownLatch done = new CountDownLatch(1);
        Core.setNumThreads(1);
        long start;
        try (FusedTracker t = FusedTracker.forReplays(replays, 30, rig, s)) {
            t.addListener(e -> frames.merge(Thread.currentThread().getName(), 1, Integer::sum));
            t.addStopListener(reason -> done.countDown());
            start = System.nanoTime();
            t.start();
            done.await(60, TimeUnit.SECONDS);
        }
        double seconds = (System.nanoTime() - start) / 1e9;
        StringBuilder sb = new StringBuilder();
        // thread "treps-head-tracker-i" is camera which[i]
        for (Map.Entry<String, Integer> e : frames.entrySet()) {
            int i = Integer.parseInt(e.getKey().substring(FusedTracker.THREAD_NAME.length()));
            sb.append(sb.length() == 0 ? "" : ", ").append(String.format("cam%d %.1f", which[i], e.getValue() / seconds));
        }
        return sb.toString();
    }
}
