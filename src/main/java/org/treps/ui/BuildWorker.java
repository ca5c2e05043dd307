package org.treps.ui;

import java.util.List;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.function.Consumer;
import javax.swing.SwingWorker;
import org.treps.compose.BuildCancelledException;
import org.treps.compose.BuildOptions;
import org.treps.compose.Surface;
import org.treps.compose.SurfaceBuilder;
import org.treps.filters.FilterChain;
import org.treps.model.HeightMap;
import org.treps.model.Painting;

/**
 * Runs one tab's build off the event thread through the surface builder, reporting progress with an
 * ETA and a live height preview every few hundred strokes. Each tab has its own worker, so
 * several tabs build at once; the builder shares nothing between builds.
 */
final class BuildWorker extends SwingWorker<Surface, BuildWorker.Tick> {
    static final int LIVE_EVERY = 300;
    /** Progress reaches the event thread at most this often. */
    private static final long TICK_NANOS = 100_000_000L;

    record Tick(long done, long total, HeightMap live) {}

    private final Painting painting;
    private final FilterChain chain;
    private final PaintingTab tab;
    private final Consumer<Surface> onDone;
    private final AtomicBoolean cancel = new AtomicBoolean();
    private final long started = System.nanoTime();
    private volatile long lastTick;

    BuildWorker(PaintingTab tab, FilterChain chain, Consumer<Surface> onDone) {
        this.tab = tab;
        this.painting = tab.painting();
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
        BuildOptions options = BuildOptions.defaults()
                .withCancel(cancel::get)
                .withProgress((done, total) -> {
                    long now = System.nanoTime();
                    if (now - lastTick < TICK_NANOS && done < total) return;
                    lastTick = now;
                    publish(new Tick(done, total, null));
                })
                .withLiveView((partial, done, total) -> publish(new Tick(done, total, partial)), liveEvery(painting.strokeCount()));
        return SurfaceBuilder.build(painting, chain, options);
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
