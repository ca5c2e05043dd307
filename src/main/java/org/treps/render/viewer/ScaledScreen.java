package org.treps.render.viewer;

import java.awt.Canvas;
import java.awt.Color;
import java.awt.Graphics;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.Toolkit;
import java.awt.image.BufferedImage;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.atomic.AtomicLong;
import org.treps.render.Sharpen;
import org.treps.render.Ssim;

/**
 * Shows an off-screen viewer's frames in a plain AWT canvas, drawn smaller than the canvas when frames run late and
 * scaled up to fill it: sharpened ({@link Sharpen}) and stretched bilinearly, which keeps more of a full-size frame than
 * the stretch alone (SSIM 0.960 against 0.951 for the kiosk's frames at 0.7). Java 3D cannot draw an on-screen
 * Canvas3D below its component's size and X11 has no drawable scaling, so a smaller frame has to be an off-screen one.
 * One thread, "treps-scaled-render", draws: a frame whenever the viewer wants one (a light sweep or a polled source:
 * frame after frame; a new head position, a key: one), at the scale a {@link RenderScale} picks from the frame times
 * (one for frames that come one after another, for the frame rate; a tighter one for frames drawn on demand, for the
 * latency), or at a fixed scale; a view that rests for {@link #REST_NANOS} at a reduced scale gets one full-size frame,
 * after which moving frames go on at the reduced scale. {@link #framesShown()} counts frames put on the screen, which is
 * what {@link FrameCounter} reports for the viewer from then on.
 * <p>
 * {@link #close()} stops the thread and waits for its frame to finish: it must come before the viewer closes, since a
 * frame drawn while Java 3D tears the context down is what crashed llvmpipe (docs/decisions/kiosk-stops-the-renderer-first.md).
 */
public final class ScaledScreen implements AutoCloseable {
    /**
     * How long the view must stay unchanged before a reduced frame is drawn again at full size. A full-size frame costs
     * two to three reduced ones and cannot be cut short, so a visitor who moves again during it waits for it: a second
     * (a visitor standing, looking) and not the pauses of a few hundred ms within a movement (a turn, a few frames in
     * which the tracker loses a face at the edge of the picture), which at 0.3 s each drew one (docs/performance.md).
     */
    static final long REST_NANOS = 1_000_000_000L;
    /** The frame rate the automatic scale aims at while frames come one after another (a light sweep). */
    public static final double TARGET_FPS = 30;
    /**
     * The rate it aims at for frames drawn on demand, each for a new head position (or a key): a frame within three
     * quarters of the camera's 30 Hz interval, 25 ms. The renderer is then idle when the next position arrives, so no
     * position waits for an earlier frame to finish, and capture to screen is the detection plus one frame; at the
     * 30 fps budget the renderer is busy nearly all the time and a new position waits half a frame on average.
     */
    static final double ON_DEMAND_FPS = 40;

    private final CanvasViewer viewer;
    private final RenderScale auto, onDemand;   // the scales of free-running frames and of frames drawn on demand
    private final double fixed;
    private final Surface surface = new Surface();
    private final Thread thread;
    private final Object signal = new Object();
    private final AtomicLong shown = new AtomicLong();
    private boolean wanted = true, stopping;
    private CompletableFuture<Quality> qualityAsked;
    private volatile double scaleShown = 1;
    private volatile BufferedImage last;
    private BufferedImage sharpened;   // a reduced frame as shown, one buffer for the size of the moment
    private int bufferW, bufferH;
    private double windowAspect = Double.NaN;
    private long lastFrameAt;

    /** Hears each frame shown, on the render thread: when its frame work began (offsets taken) and when it was on screen. */
    @FunctionalInterface
    public interface FrameShown {
        void shown(long startedNanos, long shownNanos, double scale);
    }

    private volatile FrameShown frameShown = (a, b, c) -> {};

    /** {@code listener} hears every frame shown from now on (a latency benchmark); it must be quick. */
    public void onFrameShown(FrameShown listener) { frameShown = java.util.Objects.requireNonNull(listener); }

    /** What a frame at a reduced scale loses: SSIM of its luminance, scaled up, against a full-size frame of the same view. */
    public record Quality(double scale, double ssim) {}

    private ScaledScreen(CanvasViewer viewer, RenderScale auto, RenderScale onDemand, double fixed) {
        if (!viewer.canvas().isOffScreen()) throw new IllegalArgumentException("a scaled screen shows an off-screen viewer (Canvases.offScreen)");
        this.viewer = viewer;
        this.auto = auto;
        this.onDemand = onDemand;
        this.fixed = fixed;
        surface.setBackground(Color.BLACK);
        viewer.whenFrameWanted(this::want);
        viewer.countFramesBy(shown::get);
        surface.addComponentListener(new java.awt.event.ComponentAdapter() {
            @Override public void componentResized(java.awt.event.ComponentEvent e) { want(); }
        });
        thread = new Thread(this::run, "treps-scaled-render");
        thread.setDaemon(true);
        thread.start();
    }

    /**
     * Frames at the scale that holds {@link #TARGET_FPS} while they come one after another, at the one that draws each
     * within {@link #ON_DEMAND_FPS}'s budget while they come on demand (a moving visitor), full size when the view rests.
     */
    public static ScaledScreen auto(CanvasViewer viewer) { return auto(viewer, new RenderScale(TARGET_FPS), new RenderScale(ON_DEMAND_FPS)); }

    /** Frames at the scales {@code running} and {@code onDemand} decide (tests give them frame rates no frame can keep). */
    static ScaledScreen auto(CanvasViewer viewer, RenderScale running, RenderScale onDemand) { return new ScaledScreen(viewer, running, onDemand, 1); }

    /** Frames at the scale {@code scale} decides, however they come. */
    static ScaledScreen auto(CanvasViewer viewer, RenderScale scale) { return auto(viewer, scale, scale); }

    /** Every frame at {@code scale} (0 < scale <= 1) of the screen's size. */
    public static ScaledScreen fixed(CanvasViewer viewer, double scale) {
        if (!(scale > 0 && scale <= 1)) throw new IllegalArgumentException("a render scale must be in (0, 1], was " + scale);
        return new ScaledScreen(viewer, null, null, scale);
    }

    /** The component to put in a window: the frames fill it, and the keys and the mouse go to it. */
    public Canvas component() { return surface; }

    /** Frames put on the screen so far. */
    public long framesShown() { return shown.get(); }

    /** The scale of the frame shown last. */
    public double scale() { return scaleShown; }

    /** Whether the render thread still runs (until {@link #close()}). */
    public boolean drawing() { return thread.isAlive(); }

    /** Whether the scale follows the frame times ({@link #auto}). */
    public boolean automatic() { return auto != null; }

    /**
     * The frame as it is shown now, at the scale of the moment, against a full-size frame of the same view (the render
     * thread draws both between two frames, with the view's work held for them). Completes once drawn.
     */
    public CompletableFuture<Quality> quality() {
        synchronized (signal) {
            if (qualityAsked == null) qualityAsked = new CompletableFuture<>();
            signal.notifyAll();
            return qualityAsked;
        }
    }

    private void want() {
        synchronized (signal) {
            wanted = true;
            signal.notifyAll();
        }
    }

    private void run() {
        try {
            while (true) {
                boolean rest;
                CompletableFuture<Quality> q;
                synchronized (signal) {
                    while (true) {
                        if (stopping) return;
                        if (wanted || qualityAsked != null || viewer.freeRuns() && surface.isShowing()) { rest = false; break; }
                        long restIn = lastFrameAt + REST_NANOS - System.nanoTime();
                        if (scaleShown < 1 && restIn <= 0) { rest = true; break; }
                        // a free-running view before the window shows, or a rest to come: look again soon
                        signal.wait(scaleShown < 1 ? Math.max(1, restIn / 1_000_000) : 100);
                    }
                    wanted = false;
                    q = qualityAsked;
                    qualityAsked = null;
                }
                if (q != null) { measure(q); continue; }
                // the resting frame is drawn at full size but leaves the automatic scale where it was: when the view moves
                // again its frames come at once at the scale that kept time, not after re-learning it from full size
                RenderScale decides = auto == null || rest ? null : viewer.freeRuns() ? auto : onDemand;
                draw(rest ? 1 : decides != null ? decides.scale() : fixed, decides);
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    /** One frame at {@code scale}, shown; its time goes to {@code decides} (or nowhere: null). */
    private void draw(double scale, RenderScale decides) {
        int w = surface.getWidth(), h = surface.getHeight();
        if (w <= 0 || h <= 0) return;   // not laid out yet: the resize asks again
        long start = System.nanoTime();
        BufferedImage image = shown(render(w, h, scale, true), w, h);
        show(image, w, h);
        lastFrameAt = System.nanoTime();
        shown.incrementAndGet();
        scaleShown = scale;
        frameShown.shown(start, lastFrameAt, scale);
        if (decides != null) decides.frameTook(lastFrameAt - start);
    }

    private BufferedImage render(int w, int h, double scale, boolean frameWork) {
        // the true window's frustum is the screen's, whatever the buffer of the moment
        double aspect = (double) h / w;
        if (aspect != windowAspect) {
            windowAspect = aspect;
            viewer.setWindowAspect(aspect);
        }
        int bw = Math.max(1, (int) Math.round(w * scale)), bh = Math.max(1, (int) Math.round(h * scale));
        if (bw != bufferW || bh != bufferH) {
            Canvases.resizeOffScreen(viewer.canvas(), bw, bh);
            bufferW = bw;
            bufferH = bh;
        }
        return frameWork ? viewer.renderOffScreen() : viewer.renderAgain();
    }

    /**
     * The frame as it goes to the screen: a reduced one sharpened ({@link Sharpen}, before the bilinear stretch), a
     * full-size one as drawn. The quality check scores exactly this. Remembered for repaints.
     */
    private BufferedImage shown(BufferedImage drawn, int w, int h) {
        BufferedImage image = drawn;
        if (drawn.getWidth() != w || drawn.getHeight() != h) {
            if (sharpened == null || sharpened.getWidth() != drawn.getWidth() || sharpened.getHeight() != drawn.getHeight())
                sharpened = new BufferedImage(drawn.getWidth(), drawn.getHeight(), BufferedImage.TYPE_INT_RGB);
            image = Sharpen.of(drawn, sharpened);
        }
        last = image;
        return image;
    }

    private void show(BufferedImage image, int w, int h) {
        Graphics g = surface.getGraphics();
        if (g == null) return;
        try {
            paintScaled((Graphics2D) g, image, w, h);
        } finally {
            g.dispose();
        }
        Toolkit.getDefaultToolkit().sync();   // the frame is on the X server, not queued: a frame counted is a frame shown
    }

    private static void paintScaled(Graphics2D g, BufferedImage image, int w, int h) {
        if (image.getWidth() != w || image.getHeight() != h)
            g.setRenderingHint(RenderingHints.KEY_INTERPOLATION, RenderingHints.VALUE_INTERPOLATION_BILINEAR);
        g.drawImage(image, 0, 0, w, h, null);
    }

    /** Draws the view as it stands at the scale of the moment and at full size (two frames each: the first may show the state before) and compares. */
    private void measure(CompletableFuture<Quality> q) {
        try {
            int w = surface.getWidth(), h = surface.getHeight();
            double scale = scaleShown;
            render(w, h, scale, false);
            BufferedImage small = copy(shown(render(w, h, scale, false), w, h));
            render(w, h, 1, false);
            BufferedImage full = render(w, h, 1, false);
            BufferedImage up = new BufferedImage(w, h, BufferedImage.TYPE_INT_RGB);
            Graphics2D g = up.createGraphics();
            paintScaled(g, small, w, h);
            g.dispose();
            q.complete(new Quality(scale, Ssim.of(up, full)));
        } catch (RuntimeException e) {
            q.completeExceptionally(e);
        }
    }

    private static BufferedImage copy(BufferedImage image) {
        BufferedImage c = new BufferedImage(image.getWidth(), image.getHeight(), BufferedImage.TYPE_INT_RGB);
        Graphics2D g = c.createGraphics();
        g.drawImage(image, 0, 0, null);
        g.dispose();
        return c;
    }

    /** Stops drawing; returns once the frame under way (if any) has finished. Safe to call twice. */
    @Override public void close() throws InterruptedException {
        synchronized (signal) {
            stopping = true;
            signal.notifyAll();
        }
        if (Thread.currentThread() != thread) thread.join(5000);
    }

    /** The canvas the frames are shown in; it repaints the last frame when X asks (an expose) and never clears first. */
    private final class Surface extends Canvas {
        @Override public void update(Graphics g) { paint(g); }

        @Override public void paint(Graphics g) {
            BufferedImage image = last;
            if (image != null) paintScaled((Graphics2D) g, image, getWidth(), getHeight());
        }
    }
}
