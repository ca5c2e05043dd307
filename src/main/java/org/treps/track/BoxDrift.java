package org.treps.track;

import java.util.ArrayDeque;
import java.util.Deque;

/**
 * Whether a face box has drifted beyond the detector's noise: a least-squares line through its centre (x and y) and
 * through the log of its width over the last {@value #WINDOW_SECONDS} s, whose drift across that span is
 * {@value #SIGNIFICANCE} times what the noise alone would give. A still face's box jitters frame to frame (the
 * printed portrait of the busy-room replays by 0.5 px in x, 0.3 px in y and 1.5 % in width, whatever its size; the
 * far visitors by 0.3-0.5 px); a line through many frames averages that jitter away, so a far visitor walking
 * 0.4 px a frame shows in 6-8 frames and one walking 2 px a frame in 2, where a threshold on the distance from the
 * first box (0.15 widths) needed 8-20 frames and let the first box's own jitter count. Measured on every replay's
 * tracks in docs/head-tracking.md ("Portraits are scenery"). Not thread-safe.
 */
final class BoxDrift {
    /** The span of frames a line is fitted through... */
    static final double WINDOW_SECONDS = 0.4;
    /**
     * ...once it holds this many (two boxes make a line whatever the noise). Three, so that at 10 fps a walking visitor
     * shows within 0.2 s; the significance already counts how few they are (the portrait's highest with 3 to 5: 2.6).
     */
    static final int MIN_SAMPLES = 3;
    /** The box centre's frame-to-frame noise, pixels (measured on the still portrait: 0.48 px in x, 0.34 px in y). */
    static final double CENTRE_NOISE_PX = 0.5;
    /** The noise of log(width) (measured 1.4-4 % on still and walking faces of 18-65 px). */
    static final double SIZE_NOISE = 0.04;
    /** A drift counts when it is this many times its noise (the portrait's highest in 180 frames: 2.6). */
    static final double SIGNIFICANCE = 4.0;

    private record Sample(double seconds, double x, double y, double logWidth) {}

    private final Deque<Sample> samples = new ArrayDeque<>();

    /**
     * Adds the box seen at {@code seconds} and forgets those older than the window; a box not later than the last one
     * is ignored (a camera's view fused again when another camera's frame arrives).
     */
    void add(Box b, double seconds) {
        if (!samples.isEmpty() && seconds <= samples.peekLast().seconds()) return;
        samples.addLast(new Sample(seconds, b.centreX(), b.centreY(), Math.log(b.width())));
        while (seconds - samples.peekFirst().seconds() > WINDOW_SECONDS + 1e-9) samples.removeFirst();
    }

    /** Whether the boxes in the window have drifted, in position or in size, beyond the noise. */
    boolean drifted() {
        return significance() > SIGNIFICANCE;
    }

    /**
     * The larger of the centre's and the size's drift over the window, each in units of what the noise gives there;
     * 0 with fewer than {@value #MIN_SAMPLES} boxes.
     */
    double significance() {
        int n = samples.size();
        if (n < MIN_SAMPLES) return 0;
        double mt = 0, mx = 0, my = 0, ms = 0;
        for (Sample s : samples) {
            mt += s.seconds() / n;
            mx += s.x() / n;
            my += s.y() / n;
            ms += s.logWidth() / n;
        }
        double stt = 0, stx = 0, sty = 0, sts = 0;
        for (Sample s : samples) {
            double dt = s.seconds() - mt;
            stt += dt * dt;
            stx += dt * (s.x() - mx);
            sty += dt * (s.y() - my);
            sts += dt * (s.logWidth() - ms);
        }
        if (stt <= 0) return 0;
        // a line's slope has standard error noise / sqrt(stt), so its drift across the span, slope * span, has
        // noise * span / sqrt(stt); dividing both by span leaves slope * sqrt(stt) / noise
        double root = Math.sqrt(stt);
        double centre = Math.hypot(stx, sty) / stt * root / CENTRE_NOISE_PX;
        double size = Math.abs(sts) / stt * root / SIZE_NOISE;
        return Math.max(centre, size);
    }
}
