package org.treps.track;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.function.Consumer;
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
public final class FusedTracker implements AutoCloseable {
    public static final String THREAD_NAME = "treps-head-tracker-";
    static final double REOPEN_SECONDS = 2.0;
    private final List<Supplier<FrameSource>> sources;
    private final CameraRig rig;
    private final VisitorFusion fusion;
    private final List<Consumer<FusedEvent>> listeners = new CopyOnWriteArrayList<>();
    private final List<Consumer<String>> statusListeners = new CopyOnWriteArrayList<>();
    private final List<Runnable> stopListeners = new CopyOnWriteArrayList<>();
    private final List<Thread> threads = new ArrayList<>();
    private final Object reopen = new Object();
    private final AtomicInteger alive = new AtomicInteger();
    private volatile CameraSettings settings;
    private volatile FusedEvent latest = FusedEvent.idle();
    private volatile boolean running;
    private volatile String status;
    private long origin;

    /** @param sources one per camera of {@code rig}, in its order; each opens its source on that camera's thread */
    public FusedTracker(List<Supplier<FrameSource>> sources, CameraRig rig, CameraSettings settings) {
        if (sources.size() != rig.size())
            throw new BadInputException(sources.size() + " sources for " + rig.size() + " cameras: give one source per camera of the rig");
        this.sources = List.copyOf(sources);
        this.rig = rig;
        this.settings = settings;
        this.fusion = new VisitorFusion(settings);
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
    public void addListener(Consumer<FusedEvent> l) { listeners.add(l); }

    /** Called with a one-line status when a camera fails or comes back ("camera 1: ...; the others go on"). */
    public void addStatusListener(Consumer<String> l) { statusListeners.add(l); }

    /** Called once when every camera's thread has ended (replays over, or stopped). */
    public void addStopListener(Runnable l) { stopListeners.add(l); }

    public FusedEvent latest() { return latest; }

    /** The last status line, or null while every camera works. */
    public String status() { return status; }

    public CameraRig rig() { return rig; }

    public CameraSettings settings() { return settings; }

    /** New shared settings take effect from each camera's next frame. */
    public void settings(CameraSettings s) { settings = s; }

    public boolean isRunning() { return alive.get() > 0; }

    public synchronized void start() {
        if (running) return;
        running = true;
        status = null;
        origin = System.nanoTime();
        threads.clear();
        alive.set(rig.size());
        for (int i = 0; i < rig.size(); i++) {
            int camera = i;
            Thread t = new Thread(() -> run(camera), THREAD_NAME + i);
            t.setDaemon(true);
            threads.add(t);
        }
        for (Thread t : threads) t.start();
    }

    /** Stops every camera's thread and waits up to two seconds for each. */
    public void stop() {
        List<Thread> ts;
        synchronized (this) {
            running = false;
            ts = new ArrayList<>(threads);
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

    private void run(int camera) {
        try (CameraObserver observer = new CameraObserver(camera, rig.get(camera), settings)) {
            while (running) {
                boolean ended = false;
                try (FrameSource source = sources.get(camera).get()) {
                    long offset = System.nanoTime() - origin;
                    if (status != null && status.startsWith("camera " + camera + ":")) say("camera " + camera + " is back");
                    while (running) {
                        if (observer.settings() != settings) observer.settings(settings);
                        CameraView view;
                        try (Frame frame = source.next()) {
                            if (frame == null) {
                                ended = true;
                                break;
                            }
                            CameraView seen = observer.observe(frame);
                            view = new CameraView(camera, seen.frameIndex(), seen.timestampNanos() + offset, seen.sightings(), seen.detectionMillis());
                        }
                        FusedEvent event;
                        synchronized (fusion) {
                            event = fusion.update(view);
                            observer.follow(fusion.ownerBox(camera));
                            latest = event;
                        }
                        for (Consumer<FusedEvent> l : listeners) l.accept(event);
                    }
                } catch (BadInputException e) {
                    say("camera " + camera + ": " + e.getMessage() + "; the other cameras go on, and it is re-opened every "
                            + (int) REOPEN_SECONDS + " s");
                }
                if (ended || !running) break;
                synchronized (reopen) {
                    try {
                        if (running) reopen.wait((long) (REOPEN_SECONDS * 1000));
                    } catch (InterruptedException e) {
                        break;
                    }
                }
            }
        } catch (RuntimeException e) {
            say("camera " + camera + ": head tracking stopped: " + e);
        } finally {
            if (alive.decrementAndGet() == 0) for (Runnable l : stopListeners) l.run();
        }
    }

    private void say(String line) {
        status = line;
        for (Consumer<String> l : statusListeners) l.accept(line);
    }
}
