package org.treps.ui;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.ForkJoinPool;
import java.util.concurrent.TimeUnit;
import javax.swing.JSlider;
import org.junit.jupiter.api.Test;
import org.treps.model.RgbaImage;
import org.treps.render.Lighting;
import org.treps.render.Relief;
import org.treps.render.ReliefMaps;
import org.treps.render.Shading;
import org.treps.render.Varnish;
import org.treps.render.reference.CancelToken;
import org.treps.render.reference.HorizonRenderer;

/**
 * Issue 26, the designer's preview: each change shows a reduced lit picture first and the full shadowed one after it,
 * and a change while the full one is made stops it within the rows under way; its picture never shows. The times
 * are a benchmark's (LitPreviewBenchmark, docs/performance.md); these tests wait on the preview's counts.
 */
class ProgressiveLitPreviewTest extends GuiTestBase {

    @Test void eachChangeShowsTheReducedPictureAndThenTheFullShadowedOne() {
        Path sample = Path.of("samples", "astronaut-strokes").toAbsolutePath();
        onEdt(() -> { main.openPainting(sample); return null; });
        waitFor("the sample is open", () -> main.currentTab().painting() != null, 30);
        PaintingTab tab = onEdt(main::currentTab);
        press(window.button("tool.build"));
        waitFor("the build finished", () -> !tab.building() && tab.surface() != null, 120);
        assertThat(onEdt(tab::previewShadows)).as("shadows are on by default").isTrue();
        LitPreview preview = onEdt(tab::litPreview);
        int firstBefore = onEdt(preview::firstPictures), fullBefore = onEdt(preview::renders);
        press(window.toggleButton("previewLit"));
        waitFor("the full picture", () -> preview.renders() > fullBefore && preview.showsFull(), 60);
        // the reduced picture is only ever shown before the full one of its change (LitPreview.showFirst)
        assertThat(onEdt(preview::firstPictures)).as("reduced pictures shown").isEqualTo(firstBefore + 1);
        assertThat(onEdt(preview::renders)).as("full pictures shown").isEqualTo(fullBefore + 1);
        assertThat(shown(tab)).isEqualTo(fastPath(tab, Lighting.defaults()).pixels());

        JSlider gloss = (JSlider) window.slider("varnishGloss").target();
        onEdt(() -> { gloss.setValue(60); return null; });
        waitFor("the full picture of the varnished surface", () -> preview.renders() > fullBefore + 1 && preview.showsFull(), 60);
        assertThat(onEdt(preview::firstPictures)).as("reduced pictures shown").isEqualTo(firstBefore + 2);
        assertThat(shown(tab)).isEqualTo(fastPath(tab, Lighting.defaults().withVarnish(Varnish.NONE.withGloss(0.6))).pixels());
    }

    @Test void aChangeDuringTheFullPictureStopsItWithinTheRowsUnderWay() throws Exception {
        Path folder = TestPaintings.strokes(work.resolve("p"), 320, 240, 400);
        onEdt(() -> { main.openPainting(folder); return null; });
        waitFor("the painting is open", () -> main.currentTab().painting() != null, 20);
        PaintingTab tab = onEdt(main::currentTab);
        onEdt(() -> { tab.build(s -> {}); return null; });
        waitFor("the build finished", () -> !tab.building() && tab.surface() != null, 60);
        LitPreview preview = onEdt(tab::litPreview);
        // every thread that finishes a row of the next full render waits there until the change has been made: no
        // row of it can end after the cancel unless it was under way when the cancel came
        CountDownLatch held = new CountDownLatch(1), release = new CountDownLatch(1);
        onEdt(() -> {
            preview.onFullRow(y -> {
                held.countDown();
                try {
                    release.await(60, TimeUnit.SECONDS);
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                }
            });
            return null;
        });
        CancelToken old;
        int fullBefore, stoppedBefore;
        try {
            press(window.toggleButton("previewLit"));
            assertThat(held.await(60, TimeUnit.SECONDS)).as("the full render finished a row").isTrue();
            old = onEdt(preview::fullToken);
            fullBefore = onEdt(preview::renders);
            stoppedBefore = onEdt(preview::stopped);
            onEdt(() -> {
                preview.onFullRow(y -> {});   // the change's own render runs freely
                ((JSlider) window.slider("varnishGloss").target()).setValue(100);
                return null;
            });
            assertThat(old.cancelled()).as("the change cancelled the render under way").isTrue();
        } finally {
            release.countDown();
        }
        waitFor("the held render stopped", () -> preview.stopped() > stoppedBefore, 30);
        waitFor("the changed picture", () -> preview.showsFull(), 60);
        assertThat(onEdt(preview::renders)).as("full pictures shown since the change: the new one, never the stale one").isEqualTo(fullBefore + 1);
        assertThat(shown(tab)).isEqualTo(fastPath(tab, Lighting.defaults().withVarnish(Varnish.NONE.withGloss(1))).pixels());
        int threads = ForkJoinPool.getCommonPoolParallelism() + 1;   // the pool's workers and the worker that calls them
        assertThat(old.rowsAfterCancel()).as("rows finished after the cancel").isLessThanOrEqualTo(threads);
        assertThat(old.rowsDone()).as("rows of the stopped render, of 240").isLessThanOrEqualTo(2 * threads).isLessThan(240);
    }

    /** What the preview's full picture of the tab's maps must be under {@code lighting}. */
    private RgbaImage fastPath(PaintingTab tab, Lighting lighting) {
        return onEdt(() -> HorizonRenderer.render(tab.colour(), tab.normal(), ReliefMaps.bake(tab.height(), tab.reliefDepth()),
                Relief.DEFAULT, Shading.PHONG, lighting, new CancelToken()));
    }

    private int[] shown(PaintingTab tab) {
        BufferedImage b = onEdt(() -> tab.imagePane().image(PreviewMode.LIT));
        int[] px = b.getRGB(0, 0, b.getWidth(), b.getHeight(), null, 0, b.getWidth());
        for (int i = 0; i < px.length; i++) px[i] |= 0xff000000;
        return px;
    }
}
