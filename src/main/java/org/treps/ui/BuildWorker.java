package org.treps.ui;

import java.util.List;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.function.Consumer;
import javax.swing.SwingWorker;
import org.treps.compose.BuildCancelledException;
import org.treps.compose.BuildOptions;
import org.treps.compose.LiveNormals;
import org.treps.compose.Surface;
import org.treps.compose.SurfaceBuilder;
import org.treps.filters.FilterChain;
import org.treps.model.HeightMap;
import org.treps.model.Painting;
import org.treps.model.RgbaImage;
import org.treps.render.reference.LivePreview;

/**
 * Runs one tab's build off the event thread through the surface builder, reporting progress with an
 * ETA, a live height preview every few hundred strokes and, while the Lit preview shows or a viewer
 * opened from the tab is open, the lit surface growing as the strokes land. Each tab has its own worker, so
 * several tabs build at once; the builder shares nothing between builds.
 */
final class BuildWorker extends SwingWorker<Surface, BuildWorker.Tick> {
    static final int LIVE_EVERY = 300;
    /** The longest side the lit live frames are lit at. */
    static final int LIVE_LIT_SIDE = 320;
    /** Progress reaches the event thread at most this often. */
    private static final long TICK_NANOS = 100_000_000L;

    record Tick(long done, long total, HeightMap live) {}

    private final Painting painting;
    /** What the lit live view is lit in: the painting's colour image, read once on the event thread. */
    private final RgbaImage colour;
    /** Lights the live frames; made by the LiveNormals thread on its first frame. */
    private LivePreview preview;
    private int[] lastLit;
    private final FilterChain chain;
    private final PaintingTab tab;
    private final Consumer<Surface> onDone;
    private final AtomicBoolean cancel = new AtomicBoolean();
    private final long started = System.nanoTime();
    private volatile long lastTick;

    /** The colour choice the build composites the strokes' colours for, or null for none. */
    private final BuildOptions.Colour colourChoice;

    /** @param colourChoice composite the strokes' colours too (null: no) */
    BuildWorker(PaintingTab tab, FilterChain chain, BuildOptions.Colour colourChoice, Consumer<Surface> onDone) {
        this.tab = tab;
        this.painting = tab.painting();
        this.colourChoice = colourChoice;
        // the live frames are lit in the colour now in effect; the composite of this build comes with its end
        this.colour = tab.colour();
        this.chain = chain;
        this.onDone = onDone;
    }

    void requestCancel() { cancel.set(true); }

    /**
     * Every few hundred strokes, but at most about a hundred previews a build: each one copies the
     * canvas, which on a million-stroke 4096x4096 painting would otherwise cost more than the build.
     */
    static int liveEvery(int strokes) {
        return Math.max(LIVE_EVERY, strokes / 100);
    }

    @Override protected Surface doInBackground() {
        try (LiveNormals lit = new LiveNormals(chain, this::lightFrame)) {
            return build(lit);
        }
    }

    /**
     * The lit live view: while the tab shows its Lit preview, partial canvases also go to {@code lit},
     * which lights them on its own thread at most every ~100 ms (LiveNormals keeps that to at most half the time, on one low-priority thread).
     */
    private Surface build(LiveNormals lit) {
        BuildOptions options = BuildOptions.defaults()
                .withColour(colourChoice)
                .withCancel(cancel::get)
                .withProgress((done, total) -> {
                    long now = System.nanoTime();
                    if (now - lastTick < TICK_NANOS && done < total) return;
                    lastTick = now;
                    publish(new Tick(done, total, null));
                })
                .withLiveView((partial, done, total) -> {
                    publish(new Tick(done, total, partial));
                    if (tab.showsLit() || tab.liveViewers().any()) lit.update(partial, done, total);
                }, liveEvery(painting.strokeCount()));
        return SurfaceBuilder.build(painting, chain, options);
    }

    /**
     * On the LiveNormals thread: the CPU Phong of the partial surface, handed to the tab on the event thread.
     * Lit at most {@link #LIVE_LIT_SIDE} pixels long and scaled back up; the finished build gets the
     * full-size preview.
     */
    private void lightFrame(LiveNormals.Frame f) {
        if (cancel.get()) return;
        // the viewers opened from this tab grow too (they light the frame themselves, on the GPU)
        tab.liveViewers().show(colour, f.normals(), true);
        if (!tab.showsLit()) return;
        if (preview == null) preview = new LivePreview(colour, LIVE_LIT_SIDE);
        RgbaImage lit = preview.light(f.normals());
        boolean changed = !java.util.Arrays.equals(lit.pixels(), lastLit);
        lastLit = lit.pixels();
        // nearest-neighbour scaling: a live frame is a glimpse, and bilinear would cost as much as the lighting
        java.awt.image.BufferedImage full = new java.awt.image.BufferedImage(colour.width(), colour.height(), java.awt.image.BufferedImage.TYPE_INT_ARGB);
        java.awt.Graphics2D g = full.createGraphics();
        g.drawImage(PreviewImages.colour(lit), 0, 0, colour.width(), colour.height(), null);
        g.dispose();
        javax.swing.SwingUtilities.invokeLater(() -> {
            if (!cancel.get()) tab.liveLit(full, changed);
        });
    }

    @Override protected void process(List<Tick> ticks) {
        if (cancel.get()) return;
        Tick last = ticks.get(ticks.size() - 1);
        double elapsed = (System.nanoTime() - started) / 1e9;
        double eta = last.done() > 0 && last.total() > 0 ? elapsed * (last.total() - last.done()) / last.done() : Double.NaN;
        tab.statusBar().progress(last.done(), last.total(), eta);
        for (int i = ticks.size() - 1; i >= 0; i--) {
            if (ticks.get(i).live() != null) {
                tab.liveHeight(ticks.get(i).live());
                break;
            }
        }
    }

    @Override protected void done() {
        tab.statusBar().progressDone();
        try {
            Surface s = get();
            onDone.accept(s);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        } catch (ExecutionException e) {
            if (e.getCause() instanceof BuildCancelledException c) {
                tab.error("Cancelled: " + c.getMessage() + "; the previous maps are kept");
                tab.restorePreviews();
            } else {
                tab.error(ErrorDialogs.show(tab, "building " + painting.name(), e.getCause()));
                tab.restorePreviews();
            }
        } finally {
            tab.buildFinished(this);
        }
    }
}
