package org.treps.bench.track;

import java.awt.EventQueue;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.atomic.AtomicReference;
import java.util.function.Supplier;
import org.treps.filters.Edges;
import org.treps.filters.NormalMapFilter;
import org.treps.model.CameraRig;
import org.treps.model.CameraSettings;
import org.treps.model.HeightMap;
import org.treps.model.RgbaImage;
import org.treps.model.RigCamera;
import org.treps.model.YAxis;
import org.treps.render.Light;
import org.treps.render.Lighting;
import org.treps.render.Relief;
import org.treps.render.ReliefMaps;
import org.treps.render.Shading;
import org.treps.render.viewer.CanvasViewer;
import org.treps.render.viewer.ViewerOffset;
import org.treps.render.viewer.ViewerWindow;
import org.treps.render.viewer.Viewers;
import org.treps.track.CameraSettingsFile;
import org.treps.track.Frame;
import org.treps.track.FrameSource;
import org.treps.track.FrameSources;
import org.treps.track.FusedEvent;
import org.treps.track.FusedTracker;
import org.treps.track.OpenCv;
import org.treps.ui.TrackedView;

/**
 * {@link EndToEndLatency} for several cameras: the arc replay's cameras (multicam_arc, 320x240; 0 and 2 by default)
 * each replayed in real time at 30 fps and looped (as {@code kiosk --replay A --replay B --loop} reads them), the
 * {@link FusedTracker} with a thread per camera, and the same real Java 3D viewer (Phong, shadows, occlusion, true
 * window) drawing on fused events through the kiosk's source ({@link TrackedView#follow}). Per camera frame: capture
 * (the paced replay hands it out), event (the fused event its camera's thread made of it), rendered (the end of the
 * swap of the first frame that took it).
 * <pre>xvfb-run -a -s "-screen 0 1920x1080x24" java -cp target/test-classes:target/classes:$(cat cp.txt) \
 *     org.treps.bench.track.FusedEndToEndLatency [seconds [width height [cameras, e.g. 0,2 or 0,1,2]]]</pre>
 */
public final class FusedEndToEndLatency {
    public static void main(String[] args) throws Exception {
        double seconds = args.length > 0 ? Double.parseDouble(args[0]) : 20;
        int width = args.length > 2 ? Integer.parseInt(args[1]) : 640, height = args.length > 2 ? Integer.parseInt(args[2]) : 360;
        String[] which = (args.length > 3 ? args[3] : "0,2").split(",");
        OpenCv.load();
        Path folder = Path.of(FusedEndToEndLatency.class.getResource("/track/multicam_arc/truth.csv").toURI()).getParent();
        CameraRig full = CameraSettingsFile.loadRig(folder.resolve("rig.properties"));
        CameraSettings settings = CameraSettingsFile.load(folder.resolve("rig.properties"));
        // one key per camera frame: camera * 1,000,000 + its index
        Map<Long, Long> captured = new ConcurrentHashMap<>(), heard = new ConcurrentHashMap<>(), taken = new ConcurrentHashMap<>();
        Map<FusedEvent, Long> keys = new ConcurrentHashMap<>();
        List<RigCamera> cams = new ArrayList<>();
        List<Supplier<FrameSource>> sources = new ArrayList<>();
        for (int i = 0; i < which.length; i++) {
            int k = Integer.parseInt(which[i].trim()), camera = i;
            cams.add(full.get(k));
            FrameSource paced = FrameSources.loopedReplay(folder.resolve("cam" + k), 30);
            FrameSource stamped = new FrameSource() {
                @Override public Frame next() {
                    Frame f = paced.next();
                    if (f != null) captured.put(camera * 1_000_000L + f.index(), System.nanoTime());
                    return f;
                }
                @Override public String description() { return paced.description(); }
                @Override public void close() { paced.close(); }
            };
            sources.add(() -> stamped);
        }
        FusedTracker tracker = new FusedTracker(sources, new CameraRig(cams), settings);
        tracker.addListener(e -> {
            // heard on the thread of the camera whose frame made it ("treps-head-tracker-N")
            String name = Thread.currentThread().getName();
            long key = Long.parseLong(name.substring(FusedTracker.THREAD_NAME.length())) * 1_000_000L + e.frameIndex();
            keys.put(e, key);
            heard.put(key, System.nanoTime());
        });

        int cw = 1024, ch = 768;
        HeightMap heights = EndToEndLatency.ridges(cw, ch);
        var normals = new NormalMapFilter(NormalMapFilter.Method.FOUR_CROSS, 8, Edges.CLAMP, YAxis.UP).normals(heights);
        RgbaImage colour = EndToEndLatency.gradient(cw, ch);
        ReliefMaps relief = ReliefMaps.bake(heights, 8);
        AtomicReference<ViewerWindow> window = new AtomicReference<>();
        EndToEndLatency.TimedCanvas timed = new EndToEndLatency.TimedCanvas();
        CanvasViewer viewer = Viewers.create(Shading.PHONG, timed, colour, normals, relief, Relief.DEFAULT,
                Lighting.defaults().withLight(Light.white(0.2, 0.3, 0.4)), n -> {});
        EventQueue.invokeAndWait(() -> window.set(ViewerWindow.open(viewer, "fused latency", width, height)));
        java.util.function.Function<FusedEvent, ViewerOffset> map =
                e -> TrackedView.window(e, settings.screenWidthM(), timed.getHeight() / (double) Math.max(1, timed.getWidth()));
        ViewerOffset.Notifying kiosk = TrackedView.follow(tracker, map);
        viewer.setViewerOffsetSource(new ViewerOffset.Notifying() {
            @Override public ViewerOffset current() {
                FusedEvent e = tracker.latest();
                Long key = keys.get(e);
                if (key != null) taken.putIfAbsent(key, System.nanoTime());
                return map.apply(e);
            }
            @Override public void whenChanged(Runnable changed) { kiosk.whenChanged(changed); }
        }, TrackedView.WINDOW);
        Thread.sleep(3000);   // first frames, shader compiles
        timed.swaps.clear();
        long start = System.nanoTime();
        tracker.start();
        Thread.sleep((long) (seconds * 1000));
        double fps = tracker.fps();
        tracker.stop();
        List<long[]> swaps;
        synchronized (timed.swaps) { swaps = new ArrayList<>(timed.swaps); }
        EventQueue.invokeAndWait(() -> window.get().close());

        List<Double> toEvent = new ArrayList<>(), toRender = new ArrayList<>(), total = new ArrayList<>();
        int[] perCamera = new int[which.length];
        int superseded = 0;
        for (Map.Entry<Long, Long> h : heard.entrySet()) {
            Long c = captured.get(h.getKey()), t = taken.get(h.getKey());
            if (c == null) continue;
            perCamera[(int) (h.getKey() / 1_000_000L)]++;
            toEvent.add((h.getValue() - c) / 1e6);
            if (t == null) { superseded++; continue; }
            int i = 0;
            while (i < swaps.size() && swaps.get(i)[0] <= t) i++;
            if (i >= swaps.size()) continue;
            toRender.add((swaps.get(i)[1] - h.getValue()) / 1e6);
            total.add((swaps.get(i)[1] - c) / 1e6);
        }
        double run = (System.nanoTime() - start) / 1e9;
        StringBuilder rates = new StringBuilder();
        for (int i = 0; i < which.length; i++) rates.append(String.format(Locale.ROOT, " cam%s %.1f/s", which[i].trim(), perCamera[i] / run));
        System.out.printf(Locale.ROOT, "# %s fused replays (cameras %s) at 30 fps each, %.0f s; viewer %dx%d window, Phong + shadows + AO, true window, event-driven%n",
                java.time.Instant.now(), String.join(",", which), seconds, width, height);
        System.out.printf(Locale.ROOT, "fused events%s; tracker fps (slowest camera, at the end) %.1f; superseded before any frame took them %d; rendered frames %d (%.1f /s)%n",
                rates, fps, superseded, swaps.size(), swaps.size() / run);
        System.out.println("| stage | median ms | 95th percentile ms | max ms |");
        System.out.println("|---|---|---|---|");
        EndToEndLatency.row("capture → fused event", toEvent);
        EndToEndLatency.row("fused event → rendered frame", toRender);
        EndToEndLatency.row("capture → rendered frame", total);
        System.exit(0);   // Java 3D's threads linger
    }
}
