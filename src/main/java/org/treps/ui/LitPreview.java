package org.treps.ui;

import java.awt.image.BufferedImage;
import java.util.concurrent.ExecutionException;
import javax.swing.SwingWorker;
import org.treps.model.HeightMap;
import org.treps.model.NormalMap;
import org.treps.model.RgbaImage;
import org.treps.render.Lighting;
import org.treps.render.Relief;
import org.treps.render.Shading;
import org.treps.render.reference.ReferenceRenderer;

/**
 * A tab's Lit preview: the render layer's CPU Phong of the maps in effect, in the tab's colour and under its Lit row's
 * lighting, made off the event thread when first looked at; with the Shadows button down and a height map it casts
 * shadows and ambient occlusion at the chain's NormalMap depth. One render runs at a time: a change while it runs
 * (a slider dragged) makes it stale, and when it ends the preview is made once more for what is asked then, so a
 * drag costs one render after another rather than one per step. On the event thread only.
 */
final class LitPreview {
    private final PaintingTab tab;
    /** The normals of the preview shown or being made; null when it must be made again. */
    private NormalMap madeFor;
    private RgbaImage colourAsked;
    /** Counts invalidations: a render begun before the last one is stale when it ends. */
    private int generation;
    private boolean running;
    private int renders;

    LitPreview(PaintingTab tab) { this.tab = tab; }

    /** What the preview shows changed: drop it, and make it again if it is showing. */
    void invalidate() {
        generation++;
        madeFor = null;
        tab.imagePane().setImage(PreviewMode.LIT, null);
        if (tab.imagePane().mode() == PreviewMode.LIT) ensure();
    }

    /** The colour the preview was last asked to light. */
    RgbaImage colourAsked() { return colourAsked; }

    /** How many renders have finished (tests). */
    int renders() { return renders; }

    /** Makes the preview unless it is there, on its way, or has nothing to light yet. */
    void ensure() {
        NormalMap n = tab.normal();
        if (n == null || tab.painting() == null || tab.imagePane().image(PreviewMode.LIT) != null || madeFor == n || running) return;
        madeFor = n;
        running = true;
        RgbaImage colour = tab.colour();
        colourAsked = colour;
        Lighting lighting = tab.litLighting();
        HeightMap h = tab.height();
        boolean relief = tab.previewShadows() && h != null && h.sameSize(colour.width(), colour.height());
        double depth = tab.reliefDepth();
        int asked = generation;
        new SwingWorker<BufferedImage, Void>() {
            @Override protected BufferedImage doInBackground() {
                return PreviewImages.colour(relief
                        ? ReferenceRenderer.render(colour, n, h, depth, Relief.DEFAULT, Shading.PHONG, lighting)
                        : ReferenceRenderer.render(colour, n, Shading.PHONG, lighting));
            }

            @Override protected void done() {
                running = false;
                renders++;
                try {
                    BufferedImage made = get();
                    if (asked == generation) {
                        tab.imagePane().setImage(PreviewMode.LIT, made);
                        tab.litRendered();
                    }
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                } catch (ExecutionException e) {
                    tab.error(ErrorDialogs.plainMessage("lighting the preview", e.getCause()));
                    UiLog.get().log(java.util.logging.Level.WARNING, "lit preview", e.getCause());
                }
                if (asked != generation) {
                    madeFor = null;
                    if (tab.imagePane().mode() == PreviewMode.LIT) ensure();
                }
            }
        }.execute();
    }
}
