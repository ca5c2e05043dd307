package org.treps.ui;

import java.awt.image.BufferedImage;
import java.util.concurrent.ExecutionException;
import java.util.function.IntConsumer;
import javax.swing.SwingUtilities;
import javax.swing.SwingWorker;
import org.treps.model.HeightMap;
import org.treps.model.NormalMap;
import org.treps.model.RgbaImage;
import org.treps.render.Relief;
import org.treps.render.Shading;
import org.treps.render.reference.CancelToken;
import org.treps.render.reference.PreviewRenderer;

/**
 * A tab's Lit preview: the render layer's CPU Phong of the maps in effect, in the tab's colour and under its Lit row's
 * lighting, made off the event thread when first looked at; with the Shadows button down and a height map it casts
 * shadows and ambient occlusion at the chain's NormalMap depth, from the horizon map ({@link PreviewRenderer}).
 * Each change shows two pictures: a reduced one at once, then the full one (one only for maps of at most
 * {@link PreviewRenderer#FIRST_SIDE} pixels). Until the first arrives the pane keeps what it showed, so a slider
 * dragged does not flash the empty pane. A change while they are made cancels them: their rows stop, and nothing of
 * theirs reaches the pane. On the event thread only.
 */
final class LitPreview {
    private final PaintingTab tab;
    private final PreviewRenderer renderer = new PreviewRenderer();
    private RgbaImage colourAsked;
    /** Counts invalidations: a picture of an earlier generation is stale and never shown. */
    private int generation;
    /** The generation the last renders were started for; the preview is made again when it falls behind. */
    private int startedFor = -1;
    /** A build's live frame is in the pane (PaintingTab.liveLit): the build shows its surface, not this preview. */
    private boolean live;
    /** The work under way, null when none. */
    private Job job;
    private int firstPictures, fullPictures, stopped;
    private boolean showsFull;
    private IntConsumer fullRowListener = y -> {};

    /** One change's two renders, each with its own token; {@code asked} is the generation they were made for. */
    private record Job(int asked, CancelToken first, CancelToken full) {
        void cancel() {
            first.cancel();
            full.cancel();
        }
    }

    /** Whether this JVM has started the preview's warm-up (PreviewRenderer.warmUp); once for all tabs; LitPreviewLatency sets it to go without. */
    static final java.util.concurrent.atomic.AtomicBoolean WARMING = new java.util.concurrent.atomic.AtomicBoolean();

    LitPreview(PaintingTab tab) {
        this.tab = tab;
        // the first tab warms the renderer up while the user opens and builds, which takes longer than the warm-up
        if (WARMING.compareAndSet(false, true)) {
            Thread warm = new Thread(PreviewRenderer::warmUp, "lit-preview-warm-up");
            warm.setDaemon(true);
            warm.setPriority(Thread.MIN_PRIORITY);
            warm.start();
        }
    }

    /** What the preview shows changed: stop the work under way, drop the picture, and make it again if it is showing. */
    void invalidate() {
        generation++;
        if (job != null) job.cancel();
        job = null;
        live = false;
        showsFull = false;
        // the picture shown stays until the change's first picture replaces it, unless nothing of that size will
        NormalMap n = tab.normal();
        BufferedImage shown = tab.imagePane().image(PreviewMode.LIT);
        if (shown != null && (n == null || shown.getWidth() != n.width() || shown.getHeight() != n.height()))
            tab.imagePane().setImage(PreviewMode.LIT, null);
        if (tab.imagePane().mode() == PreviewMode.LIT) ensure();
    }

    /** A build's live frame went into the pane: it stands for the preview until the next change. */
    void liveFrameShown() { live = true; }

    /** The colour the preview was last asked to light. */
    RgbaImage colourAsked() { return colourAsked; }

    /** How many full pictures have reached the pane (tests). */
    int renders() { return fullPictures; }

    /** How many reduced first pictures have reached the pane (tests). */
    int firstPictures() { return firstPictures; }

    /** How many renders ended without a picture, cancelled by a later change (tests). */
    int stopped() { return stopped; }

    /** Whether the pane shows the full picture of what is asked now (tests). */
    boolean showsFull() { return showsFull; }

    /** The token of the full render under way, null when none (tests read its rows after a cancel). */
    CancelToken fullToken() { return job == null ? null : job.full(); }

    /** Runs {@code listener} on the rendering thread after each row of every later full render (tests hold one there). */
    void onFullRow(IntConsumer listener) { fullRowListener = listener; }

    private void showFirst(Job mine, BufferedImage first) {
        if (mine.asked() != generation || showsFull) return;   // stale, or the full picture is already there
        tab.imagePane().setImage(PreviewMode.LIT, first);
        firstPictures++;
        tab.litRendered();
    }

    /** Makes the preview unless it is there, on its way, stands in for by a live frame, or has nothing to light yet. */
    void ensure() {
        NormalMap n = tab.normal();
        if (n == null || tab.painting() == null || startedFor == generation || live) return;
        startedFor = generation;
        RgbaImage colour = tab.colour();
        colourAsked = colour;
        HeightMap h = tab.height();
        boolean relief = tab.previewShadows() && h != null && h.sameSize(colour.width(), colour.height());
        PreviewRenderer.Request request = new PreviewRenderer.Request(colour, n, relief ? h : null, tab.reliefDepth(),
                relief ? Relief.DEFAULT : Relief.NONE, Shading.PHONG, tab.litLighting());
        Job mine = new Job(generation, new CancelToken(), new CancelToken(fullRowListener));
        job = mine;
        new SwingWorker<BufferedImage, Void>() {
            @Override protected BufferedImage doInBackground() {
                if (PreviewRenderer.hasFirst(request)) {
                    BufferedImage first = PreviewImages.colour(renderer.first(request, mine.first()));
                    // straight onto the event queue, so it comes before done(): publish() hands pictures over on a
                    // timer, and a quick full picture could overtake it
                    SwingUtilities.invokeLater(() -> showFirst(mine, first));
                }
                return PreviewImages.colour(renderer.full(request, mine.full()));
            }

            @Override protected void done() {
                if (job == mine) job = null;
                try {
                    BufferedImage made = get();
                    if (mine.asked() == generation) {
                        tab.imagePane().setImage(PreviewMode.LIT, made);
                        showsFull = true;
                        fullPictures++;
                        tab.litRendered();
                    }
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                } catch (ExecutionException e) {
                    if (e.getCause() instanceof java.util.concurrent.CancellationException) {
                        stopped++;   // a later change asked for other pictures; invalidate() has started them
                        return;
                    }
                    tab.error(ErrorDialogs.plainMessage("lighting the preview", e.getCause()));
                    UiLog.get().log(java.util.logging.Level.WARNING, "lit preview", e.getCause());
                }
            }
        }.execute();
    }
}
