package org.treps.track;

import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.function.Consumer;
import java.util.function.Supplier;
import org.opencv.core.Mat;
import org.treps.model.BadInputException;
import org.treps.model.CameraSettings;
import org.treps.model.RgbaImage;

/**
 * Runs the tracker on one named daemon thread ("treps-head-tracker"): reads frames, processes them and publishes
 * each {@link TrackingEvent} to the listeners on that thread (a Swing listener hands it to the EDT itself, and
 * should coalesce). The viewer polls {@link #latest()}, which never blocks. A camera that is missing or stops
 * ends the thread with a one-line {@link #failure()}; {@link #start()} again retries.
 */
public final class HeadTracker implements EyeTracker<TrackingEvent> {
    public static final String THREAD_NAME = "treps-head-tracker";
    private final Supplier<FrameSource> sources;
    private final List<Consumer<TrackingEvent>> listeners = new CopyOnWriteArrayList<>();
    private final List<Consumer<String>> stopListeners = new CopyOnWriteArrayList<>();
    private final List<Consumer<Frame>> frameListeners = new CopyOnWriteArrayList<>();
    private volatile CameraSettings settings;
    private volatile TrackingEvent latest = TrackingEvent.idle();
    private volatile String failure;
    private volatile Throwable failureCause;
    private volatile TrackedFrame lastFrame;
    private volatile boolean keepFrames;
    private volatile double fps;
    /** The thread of the current run, or null; an older thread that is still stuck in a camera read sees it is not this and ends. */
    private volatile Thread active;
    /**
     * The processor of the last run that ended by itself, for the next run. A kiosk re-opens a lost camera all day;
     * a fresh detector each time would load its model again (a few MB of native memory) on a fresh thread, and glibc
     * spreads those over its per-thread arenas, which the soak test saw as resident memory creeping up.
     */
    private FrameProcessor spare;   // guarded by this

    /** @param sources opens the frame source on the tracker thread (so a slow camera never blocks the caller) */
    public HeadTracker(Supplier<FrameSource> sources, CameraSettings settings) {
        this.sources = sources;
        this.settings = settings;
    }

    /** A tracker on the camera the settings name. */
    public static HeadTracker forCamera(CameraSettings settings) {
        return new HeadTracker(() -> FrameSources.camera(settings), settings);
    }

    /** A tracker on a recorded session (PNG folder or MJPEG .avi); a folder is paced at {@code fps} like a live camera. */
    public static HeadTracker forReplay(Path replay, double fps, CameraSettings settings) {
        return new HeadTracker(() -> FrameSources.replay(replay, fps, true), settings);
    }

    /** Called on the tracker thread for every frame. */
    @Override public void addListener(Consumer<TrackingEvent> l) { listeners.add(l); }

    public void removeListener(Consumer<TrackingEvent> l) { listeners.remove(l); }

    /**
     * Called on the tracker thread with every frame as the source gave it (camera orientation, not mirrored), after
     * it is tracked and before it is released: a listener must neither keep nor change its Mat (the room light reads it).
     */
    @Override public void addFrameListener(Consumer<Frame> l) { frameListeners.add(l); }

    /** Called on the tracker thread when it ends: null after a normal end, else the one-line failure. */
    @Override public void addStopListener(Consumer<String> l) { stopListeners.add(l); }

    /** The newest event, or {@link TrackingEvent#idle()} before the first; never blocks. */
    @Override public TrackingEvent latest() { return latest; }

    /** Why the last run ended early (no camera, camera unplugged), or null. */
    public String failure() { return failure; }

    /**
     * What ended the last run early: a {@link BadInputException} (no camera, camera unplugged, replay files gone)
     * when the source failed, any other exception when the detector or tracker did; null after a normal end.
     */
    @Override public Throwable failureCause() { return failureCause; }

    @Override public boolean isRunning() { return active != null; }

    /** Frames processed per second of wall time, averaged over about the last second; 0 before two frames. */
    @Override public double fps() { return fps; }

    @Override public CameraSettings settings() { return settings; }

    /** One camera says nothing while it goes on: its failures end the run and reach the stop listeners. */
    @Override public void addStatusListener(Consumer<String> l) {}

    /** New settings take effect from the next frame. */
    public void settings(CameraSettings s) { settings = s; }

    /** Keep a copy of each processed frame for {@link #lastFrame()} (costs a conversion per frame; for the dialog). */
    public void keepFrames(boolean keep) {
        keepFrames = keep;
        if (!keep) lastFrame = null;
    }

    /** The last processed frame with its event, or null when none is kept yet. */
    public TrackedFrame lastFrame() { return lastFrame; }

    /** Starts the tracker thread; does nothing when it is already running. */
    @Override public synchronized void start() {
        if (active != null) return;
        failure = null;
        failureCause = null;
        Thread t = new Thread(this::run, THREAD_NAME);
        t.setDaemon(true);
        active = t;
        t.start();
    }

    private synchronized FrameProcessor takeSpare() {
        FrameProcessor p = spare;
        spare = null;
        if (p == null) return new FrameProcessor(settings);
        if (p.settings() != settings) p.settings(settings);
        return p;
    }

    /** Asks the thread to stop and waits up to two seconds for it; safe to call from any thread, any number of times. */
    @Override public void stop() {
        Thread t;
        FrameProcessor idle;
        synchronized (this) {
            t = active;
            active = null;
            idle = spare;
            spare = null;
        }
        if (idle != null) idle.close();
        if (t == null || t == Thread.currentThread()) return;
        t.interrupt();
        try {
            t.join(2000);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    @Override public void close() { stop(); }

    private void run() {
        String reason = null;
        Throwable cause = null;
        fps = 0;
        FrameProcessor processor = null;
        boolean keep = false;
        try (FrameSource source = sources.get()) {
            processor = takeSpare();
            long first = -1, last = -1;
            int intervals = 0;
            double interval = 0;
            while (active == Thread.currentThread()) {
                if (processor.settings() != settings) processor.settings(settings);
                TrackingEvent event;
                try (Frame frame = source.next()) {
                    if (frame == null) break;
                    event = processor.process(frame);
                    for (Consumer<Frame> l : frameListeners) l.accept(frame);
                }
                if (active != Thread.currentThread()) break; // stopped while this frame was read
                long now = System.nanoTime();
                if (last >= 0) {
                    double dt = (now - last) / 1e9, sinceFirst = (now - first) / 1e9;
                    intervals++;
                    // the mean interval over the first second, then an exponential average with a time constant of
                    // about one second: seeding the average with the first interval alone let one short gap (a late
                    // first frame, then the next one due at once) read as 60 fps from a 30 fps camera for a second
                    interval = sinceFirst < 1 ? sinceFirst / intervals : interval + Math.min(1, dt) * (dt - interval);
                    fps = interval > 0 ? 1 / interval : 0;
                } else {
                    first = now;
                }
                last = now;
                latest = event;
                if (keepFrames) lastFrame = snapshot(processor, event);
                for (Consumer<TrackingEvent> l : listeners) l.accept(event);
            }
            keep = true;
        } catch (BadInputException e) {
            reason = e.getMessage();
            cause = e;
            keep = true;   // the source failed, not the processor
        } catch (RuntimeException e) {
            reason = "head tracking stopped: " + e;
            cause = e;
        } finally {
            boolean current;
            synchronized (this) {
                current = active == Thread.currentThread();
                if (current) active = null;
                if (current && keep && processor != null && spare == null) {
                    processor.reset();
                    spare = processor;
                    processor = null;
                }
            }
            if (processor != null) processor.close();
            // a run that was stopped and replaced reports nothing: the new run owns the status now
            if (current || active == null) {
                failure = reason;
                failureCause = cause;
                for (Consumer<String> l : stopListeners) l.accept(reason);
            }
        }
    }

    private static TrackedFrame snapshot(FrameProcessor processor, TrackingEvent event) {
        Mat bgr = processor.lastColour();
        int w = bgr.cols(), h = bgr.rows();
        byte[] px = new byte[w * h * 3];
        bgr.get(0, 0, px);
        int[] argb = new int[w * h];
        for (int i = 0; i < argb.length; i++)
            argb[i] = 0xFF000000 | (px[3 * i + 2] & 0xFF) << 16 | (px[3 * i + 1] & 0xFF) << 8 | (px[3 * i] & 0xFF);
        Box window = event.face() == null ? null : EyeLocator.eyeWindow(event.face(), processor.settings());
        return new TrackedFrame(new RgbaImage(w, h, argb), event, window);
    }
}
