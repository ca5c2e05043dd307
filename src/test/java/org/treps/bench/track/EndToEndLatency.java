package org.treps.bench.track;

import java.awt.EventQueue;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.atomic.AtomicReference;
import org.jogamp.java3d.Canvas3D;
import org.jogamp.java3d.utils.universe.SimpleUniverse;
import org.treps.filters.Edges;
import org.treps.filters.NormalMapFilter;
import org.treps.model.CameraSettings;
import org.treps.model.HeightMap;
import org.treps.model.NormalMap;
import org.treps.model.RgbaImage;
import org.treps.model.YAxis;
import org.treps.render.Light;
import org.treps.render.Lighting;
import org.treps.render.Relief;
import org.treps.render.ReliefMaps;
import org.treps.render.Shading;
import org.treps.render.viewer.CanvasViewer;
import org.treps.render.viewer.ScaledScreen;
import org.treps.render.viewer.ViewerOffset;
import org.treps.render.viewer.ViewerWindow;
import org.treps.render.viewer.Viewers;
import org.treps.track.Frame;
import org.treps.track.FrameSource;
import org.treps.track.FrameSources;
import org.treps.track.HeadTracker;
import org.treps.track.OpenCv;
import org.treps.track.TrackingEvent;
import org.treps.ui.TrackedView;

/**
 * Head-tracking latency end to end, as the kiosk runs it: a recorded visitor replayed in real time at 30 fps (each
 * frame released at its timestamp, as a camera delivers it), the head tracker with default settings, and a real Java 3D
 * viewer (Phong with shadows and occlusion, true-window off-axis coupling, so the tracked eye drives the projection and
 * the parallax) in an on-screen window, drawing on tracker events through the kiosk's source ({@link TrackedView#follow};
 * {@code free-run} as the fifth argument polls from a free-running view instead, the kiosk before
 * docs/decisions/viewer-draws-on-tracker-events.md). Three times per frame, on one clock
 * (System.nanoTime):
 * <ul>
 * <li>capture: when the paced replay hands the frame out (a camera's exposure and driver delay come before this and
 *     are not measured here); how late that is after the frame's timestamp is printed too;</li>
 * <li>event: when the tracker's listeners hear its {@link TrackingEvent};</li>
 * <li>rendered: the end of the buffer swap (Canvas3D.postSwap) of the first frame that can show it. The viewer takes
 *     the tracker's latest event in a behaviour pass (each new position asks for one); a Java 3D frame shows changes made before its
 *     preRender, so "rendered" is the first postSwap whose preRender began after the viewer took the event — the
 *     upper bound, "next frame", one frame later, is reported too.</li>
 * </ul>
 * Events superseded before any frame took them are counted, not timed. Run under Xvfb (or a desktop):
 * <pre>xvfb-run -a -s "-screen 0 1920x1080x24" java -cp target/test-classes:target/classes:$(cat cp.txt) \
 *     org.treps.bench.track.EndToEndLatency [seconds [width height [replay [free-run|scaled]]]]</pre>
 * {@code scaled} shows an off-screen viewer's frames through the kiosk's {@link ScaledScreen} (--render-scale auto) in a
 * full-screen kiosk window (the size given is then the screen's); "rendered" is then when the frame was on screen: the
 * frame whose own frame work took the event (it takes the latest one after it begins), when the uniforms GL drew it
 * with (read back) are the ones that work set, else the first later frame drawn with them (both counted).
 */
public final class EndToEndLatency {
    /** A Canvas3D that notes when each frame's rendering begins and when its swap ends. */
    static final class TimedCanvas extends Canvas3D {
        volatile long preRenderNanos, lastPreRenderNanos;
        final List<long[]> swaps = java.util.Collections.synchronizedList(new ArrayList<>());   // {preRender, postSwap}

        TimedCanvas() { super(SimpleUniverse.getPreferredConfiguration()); }

        @Override public void preRender() { preRenderNanos = System.nanoTime(); }

        @Override public void postSwap() { swaps.add(new long[] {preRenderNanos, System.nanoTime()}); }
    }

    public static void main(String[] args) throws Exception {
        double seconds = args.length > 0 ? Double.parseDouble(args[0]) : 20;
        int width = args.length > 2 ? Integer.parseInt(args[1]) : 1280, height = args.length > 2 ? Integer.parseInt(args[2]) : 720;
        String replay = args.length > 3 ? args[3] : "walk_across";
        boolean freeRun = args.length > 4 && args[4].equals("free-run");   // the kiosk before event-driven frames
        boolean scaled = args.length > 4 && args[4].equals("scaled");   // the kiosk's --render-scale auto
        OpenCv.load();
        Path folder = Path.of(EndToEndLatency.class.getResource("/track/" + replay + "/truth.csv").toURI()).getParent();

        Map<Integer, Long> captured = new ConcurrentHashMap<>(), heard = new ConcurrentHashMap<>(), taken = new ConcurrentHashMap<>(),
                due = new ConcurrentHashMap<>();
        long[] origin = {Long.MIN_VALUE};
        FrameSource paced = FrameSources.loopedReplay(folder, 30);   // as the kiosk's --replay --loop
        FrameSource stamped = new FrameSource() {
            @Override public Frame next() {
                Frame f = paced.next();
                if (f == null) return null;
                long now = System.nanoTime();
                captured.put(f.index(), now);
                // the replay's clock: the first frame is on time, each later one is due at its timestamp after it
                if (origin[0] == Long.MIN_VALUE) origin[0] = now - f.timestampNanos();
                due.put(f.index(), origin[0] + f.timestampNanos());
                return f;
            }
            @Override public String description() { return paced.description(); }
            @Override public void close() { paced.close(); }
        };
        CameraSettings settings = CameraSettings.defaults();
        HeadTracker tracker = new HeadTracker(() -> stamped, settings);
        Map<Integer, Double> detection = new ConcurrentHashMap<>();
        tracker.addListener(e -> {
            heard.put(e.frameIndex(), System.nanoTime());
            detection.put(e.frameIndex(), e.detectionMillis());
        });

        int cw = 1024, ch = 768;
        HeightMap heights = ridges(cw, ch);
        NormalMap normals = new NormalMapFilter(NormalMapFilter.Method.FOUR_CROSS, 8, Edges.CLAMP, YAxis.UP).normals(heights);
        RgbaImage colour = gradient(cw, ch);
        ReliefMaps relief = ReliefMaps.bake(heights, 8);
        AtomicReference<ViewerWindow> window = new AtomicReference<>();
        TimedCanvas timed = scaled ? null : new TimedCanvas();
        Canvas3D drawn = scaled ? org.treps.render.viewer.Canvases.offScreen(width, height) : timed;
        CanvasViewer viewer = Viewers.create(Shading.PHONG, drawn, colour, normals, relief, Relief.DEFAULT,
                Lighting.defaults().withLight(Light.white(0.2, 0.3, 0.4)), n -> {});
        ScaledScreen screen = scaled ? ScaledScreen.auto(viewer) : null;
        List<long[]> frames = timed != null ? timed.swaps : java.util.Collections.synchronizedList(new ArrayList<>());   // {frame begins, on screen}
        // {frame begins, on screen, the scale in per mille}
        // ... and whether it was drawn with the state its own frame work set (GL's uniforms read back), so the frame that
        // took an event is known to show it or to have drawn the state before
        if (screen != null) screen.onFrameShown((begun, shown, scale) -> frames.add(new long[] {begun, shown, Math.round(scale * 1000),
                viewer.lastFrameShowsCurrentState() ? 1 : 0}));
        EventQueue.invokeAndWait(() -> window.set(screen == null ? ViewerWindow.open(viewer, "latency", width, height)
                : ViewerWindow.kiosk(viewer, screen, "latency", null, c -> {})));
        java.awt.Component canvas = screen != null ? screen.component() : timed;
        // the kiosk's source (TrackedView.follow), noting when the viewer first takes each event
        java.util.function.Function<TrackingEvent, ViewerOffset> map =
                e -> TrackedView.window(e, settings, canvas.getHeight() / (double) Math.max(1, canvas.getWidth()));
        ViewerOffset.Notifying kiosk = TrackedView.follow(tracker, map);
        ViewerOffset.Source source = freeRun ? () -> taking(tracker, taken, map) : new ViewerOffset.Notifying() {
            @Override public ViewerOffset current() { return taking(tracker, taken, map); }
            @Override public void whenChanged(Runnable changed) { kiosk.whenChanged(changed); }
        };
        viewer.setViewerOffsetSource(source, TrackedView.WINDOW);
        Thread.sleep(3000);   // first frames, shader compiles
        frames.clear();
        long start = System.nanoTime();
        tracker.start();
        Thread.sleep((long) (seconds * 1000));
        // the quality of the moving view's frames, checked while the visitor still moves; later events are not timed
        long checkedAt = System.nanoTime();
        ScaledScreen.Quality quality = screen == null ? null : movingQuality(screen);
        tracker.stop();
        List<long[]> swaps;
        synchronized (frames) { swaps = new ArrayList<>(frames); }
        double lastScale = screen != null ? screen.scale() : 1;
        EventQueue.invokeAndWait(() -> window.get().close());

        List<Double> detect = new ArrayList<>(), late = new ArrayList<>(), toTaken = new ArrayList<>(), toSwap = new ArrayList<>();
        List<Double> toEvent = new ArrayList<>(), toRender = new ArrayList<>(), total = new ArrayList<>(), totalNext = new ArrayList<>();
        int events = 0, superseded = 0, shownByItsFrame = 0, shownLater = 0, notInAFrame = 0;
        for (Map.Entry<Integer, Long> h : heard.entrySet()) {
            Long c = captured.get(h.getKey()), t = taken.get(h.getKey());
            if (c == null || h.getValue() > checkedAt) continue;
            events++;
            toEvent.add((h.getValue() - c) / 1e6);
            detect.add(detection.getOrDefault(h.getKey(), Double.NaN));
            late.add((c - due.get(h.getKey())) / 1e6);
            if (t == null) { superseded++; continue; }
            int i = 0;
            if (screen != null) {
                // a scaled frame takes the latest event inside its own frame work (after it began): the frame that took
                // it shows it when GL drew what that work set; otherwise the first later frame that drew the state
                while (i < swaps.size() && swaps.get(i)[1] < t) i++;
                if (i < swaps.size() && swaps.get(i)[0] <= t) {
                    if (swaps.get(i)[3] == 1) shownByItsFrame++;
                    else {
                        shownLater++;
                        i++;
                        while (i < swaps.size() && swaps.get(i)[3] == 0) i++;
                    }
                } else notInAFrame++;
            } else {
                while (i < swaps.size() && swaps.get(i)[0] <= t) i++;
            }
            if (i + 1 >= swaps.size()) continue;   // taken after the last frame we saw
            toTaken.add((t - h.getValue()) / 1e6);
            toSwap.add((swaps.get(i)[1] - t) / 1e6);
            toRender.add((swaps.get(i)[1] - h.getValue()) / 1e6);
            total.add((swaps.get(i)[1] - c) / 1e6);
            totalNext.add((swaps.get(i + 1)[1] - c) / 1e6);
        }
        double run = (System.nanoTime() - start) / 1e9;
        double[] frameMs = new double[Math.max(0, swaps.size() - 1)];
        for (int i = 1; i < swaps.size(); i++) frameMs[i - 1] = (swaps.get(i)[1] - swaps.get(i - 1)[1]) / 1e6;
        System.out.printf(Locale.ROOT, "# %s replay '%s' at 30 fps, %.0f s; viewer %dx%d window, canvas %dx%d, Phong + shadows + AO, true window, %s%n",
                java.time.Instant.now(), replay, seconds, width, height, cw, ch, freeRun ? "free-running (polled)"
                : scaled ? "event-driven frames, render scale auto (last " + lastScale + ")" : "event-driven frames");
        System.out.printf(Locale.ROOT, "tracker events %d (%.1f /s), superseded before any frame took them %d; rendered frames %d (%.1f /s), frame interval median %.1f ms%n",
                events, events / seconds, superseded, swaps.size(), swaps.size() / run, median(frameMs));
        if (screen != null) {
            Map<Long, List<Double>> byScale = new java.util.TreeMap<>();
            for (long[] f : swaps) byScale.computeIfAbsent(f[2], k -> new ArrayList<>()).add((f[1] - f[0]) / 1e6);
            StringBuilder b = new StringBuilder("frames by scale (count, median ms from its start to the screen):");
            byScale.forEach((k, v) -> b.append(String.format(Locale.ROOT, " %.2f: %d, %.1f ms;", k / 1000.0, v.size(),
                    median(v.stream().mapToDouble(Double::doubleValue).toArray()))));
            System.out.println(b);
            System.out.printf(Locale.ROOT, "quality while the visitor moves: scale %.2f, SSIM %.4f against a full-size frame%n", quality.scale(), quality.ssim());
            System.out.printf(Locale.ROOT, "events taken by a frame's work: %d drawn by that frame (GL's uniforms read back), %d only by a later one; %d taken outside a frame%n",
                    shownByItsFrame, shownLater, notInAFrame);
        }
        System.out.println("| stage | median ms | 95th percentile ms | max ms |");
        System.out.println("|---|---|---|---|");
        row("(frame due at its timestamp → handed to the tracker: the tracker is late)", late);
        row("capture → tracker event", toEvent);
        row("(the detector's own time in it)", detect);
        slowest(toEvent, detect);
        row("tracker event → rendered frame", toRender);
        row("(event → the viewer takes it)", toTaken);
        row("(taken → its frame's swap ends)", toSwap);
        row("capture → rendered frame", total);
        row("capture → rendered frame (upper bound: one frame later)", totalNext);
        System.exit(0);   // Java 3D's threads linger
    }

    /** The quality check of a moving frame: the check takes the scale of the frame shown last, a rest's full size at times. */
    private static ScaledScreen.Quality movingQuality(ScaledScreen screen) throws Exception {
        ScaledScreen.Quality q = null;
        for (int i = 0; i < 20 && (q == null || q.scale() == 1); i++) {
            long end = System.nanoTime() + 2_000_000_000L;
            while (screen.scale() == 1 && System.nanoTime() < end) Thread.sleep(5);
            q = screen.quality().get(60, java.util.concurrent.TimeUnit.SECONDS);
        }
        return q;
    }

    private static ViewerOffset taking(HeadTracker tracker, Map<Integer, Long> taken, java.util.function.Function<TrackingEvent, ViewerOffset> map) {
        TrackingEvent e = tracker.latest();
        if (e.frameIndex() >= 0) taken.putIfAbsent(e.frameIndex(), System.nanoTime());
        return map.apply(e);
    }

    /** Whether the slowest twentieth of capture → event is the detector's doing (acquire searches) or waiting for a core. */
    private static void slowest(List<Double> toEvent, List<Double> detect) {
        Integer[] order = new Integer[toEvent.size()];
        for (int i = 0; i < order.length; i++) order[i] = i;
        Arrays.sort(order, (a, b) -> Double.compare(toEvent.get(b), toEvent.get(a)));
        int n = Math.max(1, order.length / 20);
        double[] d = new double[n], t = new double[n];
        for (int i = 0; i < n && i < order.length; i++) { d[i] = detect.get(order[i]); t[i] = toEvent.get(order[i]); }
        System.out.printf(Locale.ROOT, "slowest %d captures → events: median %.1f ms, of which the detector %.1f ms%n", n, median(t), median(d));
    }

    static void row(String what, List<Double> ms) {
        double[] v = ms.stream().mapToDouble(Double::doubleValue).sorted().toArray();
        if (v.length == 0) { System.out.println("| " + what + " | – | – | – |"); return; }
        System.out.printf(Locale.ROOT, "| %s | %.1f | %.1f | %.1f |%n", what, v[v.length / 2], v[(int) Math.min(v.length - 1, Math.ceil(0.95 * v.length) - 1)], v[v.length - 1]);
    }

    static double median(double[] v) {
        if (v.length == 0) return Double.NaN;
        double[] s = v.clone();
        Arrays.sort(s);
        return s[s.length / 2];
    }

    static HeightMap ridges(int w, int h) {
        float[] z = new float[w * h];
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++) z[y * w + x] = (float) (0.5 + 0.25 * Math.sin(x * 0.05 + Math.sin(y * 0.013)) + 0.25 * Math.cos(y * 0.07 + x * 0.01));
        return new HeightMap(w, h, z);
    }

    static RgbaImage gradient(int w, int h) {
        int[] px = new int[w * h];
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++) px[y * w + x] = 0xff000000 | (x * 255 / w) << 16 | (y * 255 / h) << 8 | 0x80;
        return new RgbaImage(w, h, px);
    }
}
