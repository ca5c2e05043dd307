package org.treps.ui;

import java.util.concurrent.ExecutionException;
import java.util.concurrent.atomic.AtomicBoolean;
import javax.swing.SwingWorker;
import org.treps.compose.BuildCancelledException;
import org.treps.compose.BuildOptions;
import org.treps.compose.SurfaceBuilder;
import org.treps.model.Painting;
import org.treps.model.RgbaImage;

/**
 * A tab's strokes' colours composited for its colour choice (docs/colour.md), kept with the choice they were made
 * for. A build with the choice on makes them in its own paint-order pass; when only the choice changes (the mix, the
 * ground, the box ticked after a build) they are made here, off the event thread, from the strokes alone. On the
 * event thread only.
 */
final class CompositeColour {
    private final PaintingTab tab;
    private BuildOptions.Colour madeFor;
    private RgbaImage image;
    private BuildOptions.Colour working;
    private AtomicBoolean cancel = new AtomicBoolean();
    private int made;

    CompositeColour(PaintingTab tab) { this.tab = tab; }

    /** The composite for {@code choice}, or null when there is none yet (or {@code choice} is null). */
    RgbaImage imageFor(BuildOptions.Colour choice) {
        return choice != null && choice.equals(madeFor) ? image : null;
    }

    /** A build composited {@code colour} for {@code choice}. */
    void built(BuildOptions.Colour choice, RgbaImage colour) {
        madeFor = choice;
        image = colour;
        made++;
    }

    /** A new painting: what was made belongs to the old one. */
    void reset() {
        cancel.set(true);
        madeFor = null;
        image = null;
        working = null;
    }

    /** Whether a composite is being made now. */
    boolean working() { return working != null; }

    /** How many composites this tab has made, by a build or here. */
    int made() { return made; }

    /** Makes the composite for {@code choice} of {@code painting} unless it is there or on its way; {@link PaintingTab#colourReady()} hears when it is. */
    void request(Painting painting, BuildOptions.Colour choice) {
        if (choice == null || choice.equals(madeFor) || choice.equals(working)) return;
        cancel.set(true);
        AtomicBoolean stop = cancel = new AtomicBoolean();
        working = choice;
        tab.statusBar().timings("Compositing the strokes' colours (" + choice.mix().label + ")...");
        new SwingWorker<RgbaImage, Void>() {
            private long millis;

            @Override protected RgbaImage doInBackground() {
                long t0 = System.nanoTime();
                RgbaImage c = SurfaceBuilder.colour(painting, BuildOptions.defaults().withCancel(stop::get).withColour(choice));
                millis = (System.nanoTime() - t0) / 1_000_000;
                return c;
            }

            @Override protected void done() {
                if (stop.get() || tab.painting() != painting) return;
                working = null;
                try {
                    built(choice, get());
                    tab.statusBar().timings("Composited the strokes' colours (" + choice.mix().label + ") in " + millis + " ms");
                    tab.colourReady();
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                } catch (ExecutionException e) {
                    if (e.getCause() instanceof BuildCancelledException) return;
                    tab.error(ErrorDialogs.show(tab, "compositing the colours of " + painting.name(), e.getCause()));
                }
            }
        }.execute();
    }
}
