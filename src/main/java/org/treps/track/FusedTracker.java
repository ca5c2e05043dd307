package org.treps.track;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.function.Consumer;
import java.util.function.ObjIntConsumer;
import java.util.function.Supplier;
import org.treps.model.BadInputException;
import org.treps.model.CameraRig;
import org.treps.model.CameraSettings;

/**
 * Several cameras, one visitor: a named daemon thread per camera ("treps-head-tracker-N") reads its frames, stamps
 * them on the rig's shared clock (the moment each source was opened, plus the source's own capture time) and finds
 * their faces; each new view is fused at once with the other cameras' latest ({@link VisitorFusion}: pairing within
 * half a frame period, older views brought forward, never waiting for a slow camera). Listeners hear every
 * {@link FusedEvent} on the thread of the camera whose frame made it; {@link #latest()} never blocks.
 * <p>
 * A camera that is missing or stops delivering frames does not stop the others: it says so in one status line and
 * is re-opened every {@value #REOPEN_SECONDS} s until {@link #stop()}. A replay that ends ends its thread; when every
 * camera's thread has ended the stop listeners hear it.
 */
public final class FusedTracker implements EyeTracker<FusedEvent> {
    public static final String THREAD_NAME = "treps-head-tracker-";
    static final double REOPEN_SECONDS = 2.0;
    private final List<Supplier<FrameSource>> sources;
    private final CameraRig rig;
    private final VisitorFusion fusion;
    private final List<Consumer<FusedEvent>> listeners = new CopyOnWriteArrayList<>();
    private final List<Consumer<String>> statusListeners = new CopyOnWriteArrayList<>();
    private final List<Consumer<String>> stopListeners = new CopyOnWriteArrayList<>();
    private final List<Consumer<Frame>> frameListeners = new CopyOnWriteArrayList<>();
    private final List<ObjIntConsumer<Frame>> cameraFrameListeners = new CopyOnWriteArrayList<>();
    private final Object reopen = new Object();
    private volatile CameraSettings settings;
    private volatile FusedEvent latest = FusedEvent.idle();
    /** The run under way, or null; a thread of an older run sees it is not its own and ends. */
    private volatile Run current;
    private volatile String status;
    private volatile Throwable failureCause;
    private final double[] fps;

    /** One start's threads: each run counts its own, so a late thread of a stopped run cannot end the next one. */
    private static final class Run {
        final List<Thread> threads = new ArrayList<>();
        final AtomicInteger alive;
        final long origin = System.nanoTime();
        volatile boolean on = true;

        Run(int cameras) { alive = new AtomicInteger(cameras); }
    }

    /** @param sources one per camera of {@code rig}, in its order; each opens its source on that camera's thread */
    public FusedTracker(List<Supplier<FrameSource>> sources, CameraRig rig, CameraSettings settings) {
        if (sources.size() != rig.size())
            throw new BadInputException(sources.size() + " sources for " + rig.size() + " cameras: give one source per camera of the rig");
        this.sources = List.copyOf(sources);
        this.rig = rig;
        this.settings = settings;
        this.fusion = new VisitorFusion(settings);
        this.fps = new double[rig.size()];
    }

    /** The rig's cameras, by their device indices. */
    public static FusedTracker forCameras(CameraRig rig, CameraSettings settings) {
        List<Supplier<FrameSource>> s = new ArrayList<>();
        for (int i = 0; i < rig.size(); i++) {
            CameraSettings own = rig.get(i).applyTo(settings);
            s.add(() -> FrameSources.camera(own));
        }
        return new FusedTracker(s, rig, settings);
    }

    /** Recorded sessions, one per camera, each paced at its recorded times (or {@code fps}) like a live camera. */
    public static FusedTracker forReplays(List<Path> replays, double fps, CameraRig rig, CameraSettings settings) {
        List<Supplier<FrameSource>> s = new ArrayList<>();
        for (Path p : replays) s.add(() -> FrameSources.replay(p, fps, true));
        return new FusedTracker(s, rig, settings);
    }

    /** Called for every fused event, on the thread of the camera whose frame made it. */
    @Override public void addListener(Consumer<FusedEvent> l) { listeners.add(l); }

    /** Called with a one-line status when a camera fails or comes back ("camera 1: ...; the others go on"). */
    @Override public void addStatusListener(Consumer<String> l) { statusListeners.add(l); }

    /**
     * Called once when every camera's thread of a run has ended by itself (replays over, or every camera failed
     * for good): with null, or the last status line when a camera's tracking failed; not after {@link #stop()}.
     */
    @Override public void addStopListener(Consumer<String> l) { stopListeners.add(l); }

    /** Camera 0's frames, after they are tracked (the rig's room light reads every camera's: {@link #addCameraFrameListener}). */
    @Override public void addFrameListener(Consumer<Frame> l) { frameListeners.add(l); }

    /**
     * Every camera's frames, after they are tracked, with the camera's place in the rig: on that camera's thread, so
     * several at once (the rig's room light reads them all); a listener must neither keep nor change the Mat.
     */
    public void addCameraFrameListener(ObjIntConsumer<Frame> l) { cameraFrameListeners.add(l); }

    @Override public FusedEvent latest() { return latest; }

    /** Not a source's failure (a lost camera is re-opened by the tracker itself), only the tracker's own, or null. */
    @Override public Throwable failureCause() { return failureCause; }

    /** The slowest camera's frames a second (a camera that delivers none counts as 0 once others deliver). */
    @Override public double fps() {
        double min = Double.POSITIVE_INFINITY;
        synchronized (fps) {
            for (double f : fps) min = Math.min(min, f);
        }
        return min;
    }

    /** The last status line, or null while every camera works. */
    public String status() { return status; }

    public CameraRig rig() { return rig; }

    @Override public CameraSettings settings() { return settings; }

    /** New shared settings take effect from each camera's next frame. */
    public void settings(CameraSettings s) { settings = s; }

    @Override public boolean isRunning() { return current != null; }

    @Override public synchronized void start() {
        if (current != null) return;
        Run run = new Run(rig.size());
        status = null;
        failureCause = null;
        synchronized (fps) {
            java.util.Arrays.fill(fps, 0);
        }
        for (int i = 0; i < rig.size(); i++) {
            int camera = i;
            Thread t = new Thread(() -> run(run, camera), THREAD_NAME + i);
            t.setDaemon(true);
            run.threads.add(t);
        }
        current = run;
        for (Thread t : run.threads) t.start();
    }

    /** Stops every camera's thread and waits up to two seconds for each. */
    @Override public void stop() {
        List<Thread> ts;
        synchronized (this) {
            Run run = current;
            current = null;
            if (run == null) return;
            run.on = false;
            ts = run.threads;
        }
        synchronized (reopen) {
            reopen.notifyAll();
        }
        for (Thread t : ts) {
            if (t == Thread.currentThread()) continue;
            t.interrupt();
            try {
                t.join(2000);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                return;
            }
        }
    }

    @Override public void close() { stop(); }

    private void run(Run run, int camera) {
        try (CameraObserver observer = new CameraObserver(camera, rig.get(camera), settings)) {
            long last = -1;
            while (run.on) {
                boolean ended = false;
                try (FrameSource source = sources.get(camera).get()) {
                    long offset = System.nanoTime() - run.origin;
                    // back only with a frame: a replay's or camera's source may open lazily and fail on its first read,
                    // and a "back" line before every failed re-open told whoever read the log the camera was fine
                    boolean announced = false;
                    while (run.on) {
                        if (observer.settings() != settings) observer.settings(settings);
                        CameraView view;
                        try (Frame frame = source.next()) {
                            if (frame == null) {
                                ended = true;
                                break;
                            }
                            if (!announced) {
                                announced = true;
                                if (status != null && status.startsWith("camera " + camera + ":")) say("camera " + camera + " is back");
                            }
                            CameraView seen = observer.observe(frame);
                            view = new CameraView(camera, seen.frameIndex(), seen.timestampNanos() + offset, seen.sightings(), seen.detectionMillis());
                            if (camera == 0) for (Consumer<Frame> l : frameListeners) l.accept(frame);
                            for (ObjIntConsumer<Frame> l : cameraFrameListeners) l.accept(frame, camera);
                        }
                        if (!run.on) break;   // stopped while this frame was read
                        long now = System.nanoTime();
                        if (last >= 0) rate(camera, (now - last) / 1e9);
                        last = now;
                        FusedEvent event;
                        synchronized (fusion) {
                            event = fusion.update(view);
                            observer.follow(fusion.ownerBox(camera));
                            latest = event;
                        }
                        for (Consumer<FusedEvent> l : listeners) l.accept(event);
                    }
                } catch (BadInputException e) {
                    synchronized (fps) {
                        fps[camera] = 0;   // a camera that delivers nothing is the slowest
                    }
                    say("camera " + camera + ": " + e.getMessage() + "; the other cameras go on, and it is re-opened every "
                            + (int) REOPEN_SECONDS + " s");
                }
                if (ended || !run.on) break;
                last = -1;
                synchronized (reopen) {
                    try {
                        if (run.on) reopen.wait((long) (REOPEN_SECONDS * 1000));
                    } catch (InterruptedException e) {
                        break;
                    }
                }
            }
        } catch (RuntimeException e) {
            failureCause = e;
            say("camera " + camera + ": head tracking stopped: " + e);
        } finally {
            if (run.alive.decrementAndGet() == 0) {
                boolean mine;
                synchronized (this) {
                    mine = current == run;
                    if (mine) current = null;
                }
                // a run that was stopped reports nothing: whoever stopped it knows, and a new run owns the status now
                if (mine) for (Consumer<String> l : stopListeners) l.accept(failureCause != null ? status : null);
            }
        }
    }

    /** The camera's frame rate: the interval averaged with a time constant of about a second (as {@link HeadTracker}'s). */
    private void rate(int camera, double dt) {
        synchronized (fps) {
            double interval = fps[camera] > 0 ? 1 / fps[camera] : dt;
            interval += Math.min(1, dt) * (dt - interval);
            fps[camera] = interval > 0 ? 1 / interval : 0;
        }
    }

    private void say(String line) {
        status = line;
        for (Consumer<String> l : statusListeners) l.accept(line);
    }
}
