package org.treps.kiosk;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Instant;
import java.util.ArrayDeque;
import java.util.Deque;
import org.treps.io.AtomicFiles;
import org.treps.io.Json;
import org.treps.track.TrackState;
import org.treps.track.HeadEvent;

/**
 * What a gallery's monitoring reads ({@code --status-file F}): a small JSON object, rewritten whole (temp file,
 * then a move) every ten seconds and whenever tracking turns on or off, so a reader never sees half a file.
 * A visitor is counted when a face is tracked after the view had come to rest at the centre, i.e. after the
 * previous visitor had gone for longer than the hold and ease times.
 */
public final class KioskStatus {
    private static final long HOUR_NANOS = 3_600_000_000_000L;
    private final Path file;
    private final long startedNanos = System.nanoTime();
    private final String started = Instant.now().toString();
    private final String source;
    private final boolean locked;
    private final Deque<Long> visitors = new ArrayDeque<>();
    private boolean tracking;
    private boolean present;
    private double renderFps, askedFps, trackingFps;
    private long framesDrawn;
    private long visitorsTotal;
    private int restarts;
    private String state = "starting";

    /** @param source what the tracker reads ("camera 0", "replay frames/"), or null without tracking */
    public KioskStatus(Path file, String source, boolean locked) {
        this.file = file;
        this.source = source;
        this.locked = locked;
    }

    synchronized void tracking(boolean on) { tracking = on; }

    synchronized boolean tracking() { return tracking; }

    /** @param asked frames asked for a second: {@code render} while free-running, the head's new positions while drawing on change */
    synchronized void frameRates(double render, double asked, double tracker, long frames) {
        renderFps = render;
        askedFps = asked;
        trackingFps = tracker;
        framesDrawn = frames;
    }

    synchronized void restarts(int n) { restarts = n; }

    synchronized void state(String s) { state = s; }

    /** Counts a visitor on the first tracked face after the view rested at the centre; called for every tracker event. */
    synchronized void saw(HeadEvent e) {
        if (e.detected() && !present) {
            present = true;
            visitors.addLast(System.nanoTime());
            visitorsTotal++;
        } else if (e.state() == TrackState.CENTRED) {
            present = false;
        }
    }

    synchronized int visitorsLastHour() {
        long now = System.nanoTime();
        while (!visitors.isEmpty() && now - visitors.peekFirst() > HOUR_NANOS) visitors.removeFirst();
        return visitors.size();
    }

    synchronized String json() {
        int lastHour = visitorsLastHour();
        return Json.write(Json.object(
                "state", state,
                "updated", Instant.now().toString(),
                "started", started,
                "uptime_s", (System.nanoTime() - startedNanos) / 1_000_000_000L,
                "fps", tenths(renderFps),
                "fps_asked", tenths(askedFps),
                "frames", framesDrawn,
                "tracking", tracking,
                "motion", tracking ? "head" : "sweep",
                "tracking_fps", tracking ? tenths(trackingFps) : 0.0,
                "source", source,
                "tracking_restarts", restarts,
                "visitors_last_hour", lastHour,
                "visitors_total", visitorsTotal,
                "locked", locked));
    }

    /** A rate to one decimal, as the file has always given it (29.8). */
    private static double tenths(double v) { return Math.round(v * 10) / 10.0; }

    /** Rewrites the file; does nothing without one. */
    void write() {
        if (file == null) return;
        String text = json();
        AtomicFiles.write(file, temp -> Files.writeString(temp, text, StandardCharsets.UTF_8));
    }
}
