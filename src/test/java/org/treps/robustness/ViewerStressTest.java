package org.treps.robustness;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.EventQueue;
import java.awt.GraphicsEnvironment;
import java.util.ArrayList;
import java.util.List;
import java.util.Set;
import java.util.TreeMap;
import java.util.concurrent.atomic.AtomicReference;
import org.jogamp.java3d.Transform3D;
import org.jogamp.vecmath.Matrix3d;
import org.jogamp.vecmath.Vector3d;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.treps.compose.Surface;
import org.treps.compose.SurfaceBuilder;
import org.treps.compose.SyntheticPaintings;
import org.treps.io.chain.ChainPresets;
import org.treps.model.Painting;
import org.treps.render.Lighting;
import org.treps.render.Shading;
import org.treps.render.viewer.CanvasViewer;
import org.treps.render.viewer.Canvases;
import org.treps.render.viewer.FrameCounter;
import org.treps.render.viewer.ViewerWindow;
import org.treps.render.viewer.Viewers;

/**
 * Seed stress test 5: five Java 3D viewers (each its own painting and shading model) open at once, then closed.
 * No thread may outlive them beyond those the JVM, AWT and Java 3D keep after the first viewer has come and gone.
 * Needs an X display: run under xvfb-run.
 */
class ViewerStressTest {
    private static final Shading[] SHADINGS = {Shading.PHONG, Shading.BLINN_PHONG, Shading.GOURAUD, Shading.FLAT, Shading.COOK_TORRANCE};

    @Test void five_viewers_open_at_once_and_close_without_leaking_threads() throws Exception {
        Assumptions.assumeFalse(GraphicsEnvironment.isHeadless(), "needs an X display (run under xvfb-run)");
        List<Surface> surfaces = new ArrayList<>();
        List<Painting> paintings = new ArrayList<>();
        for (int i = 0; i < SHADINGS.length; i++) {
            Painting p = SyntheticPaintings.generate(240, 160, 300, 24, 50 + i);
            paintings.add(p);
            surfaces.add(SurfaceBuilder.build(p, ChainPresets.load("standard")));
        }
        closeAll(List.of(open(paintings.get(0), surfaces.get(0), SHADINGS[0], 0)));
        Set<Thread> baseline = settledThreads(Set.of());

        List<ViewerWindow> windows = new ArrayList<>();
        for (int i = 0; i < SHADINGS.length; i++) windows.add(open(paintings.get(i), surfaces.get(i), SHADINGS[i], i));
        // every universe draws a few frames (Java 3D's own count), however long a loaded machine takes. A viewer draws
        // when something changes (it rests between tracker events), so each frame is asked for by moving the view a
        // little, as an orbit drag would (a lighting change would not do: the flat viewer is unlit)
        long deadline = System.nanoTime() + 60_000_000_000L;
        for (int k = 1; k <= 3; k++)
            for (ViewerWindow w : windows) {
                long before = FrameCounter.framesDrawn(w.viewer());
                Transform3D moved = w.viewer().homeTransform();
                moved.mul(new Transform3D(new Matrix3d(1, 0, 0, 0, 1, 0, 0, 0, 1),
                        new Vector3d(0.01 * k, 0, 0), 1));
                w.viewer().setViewTransform(moved);
                while (FrameCounter.framesDrawn(w.viewer()) <= before) {
                    assertThat(System.nanoTime()).as("%s drew frame %d within 60 s", w.frame().getTitle(), k).isLessThan(deadline);
                    Thread.sleep(20);
                }
            }
        for (ViewerWindow w : windows) assertThat(w.frame().isShowing()).isTrue();
        closeAll(windows);

        Set<Thread> after = settledThreads(baseline);
        assertThat(describe(after, baseline)).as("threads left behind by five viewers").isEmpty();
    }

    private static ViewerWindow open(Painting p, Surface s, Shading shading, int i) throws Exception {
        AtomicReference<ViewerWindow> w = new AtomicReference<>();
        EventQueue.invokeAndWait(() -> {
            CanvasViewer viewer = Viewers.create(shading, Canvases.onScreen(), p.colour(), s.normalMap(), Lighting.defaults());
            ViewerWindow window = ViewerWindow.open(viewer, "stress " + i, 320, 220);
            window.frame().setLocation(40 + 330 * (i % 3), 40 + 260 * (i / 3));
            w.set(window);
        });
        return w.get();
    }

    private static void closeAll(List<ViewerWindow> windows) throws Exception {
        for (ViewerWindow w : windows) EventQueue.invokeAndWait(w::close);
    }

    /** Live threads once their set has stopped shrinking towards {@code target} (up to 15 s: Java 3D ends its threads lazily). */
    private static Set<Thread> settledThreads(Set<Thread> target) throws InterruptedException {
        Set<Thread> now = Thread.getAllStackTraces().keySet();
        for (int i = 0; i < 150; i++) {
            Thread.sleep(100);
            Set<Thread> next = Thread.getAllStackTraces().keySet();
            boolean extra = next.stream().anyMatch(t -> !target.contains(t));
            if (!target.isEmpty() && !extra) return next;
            if (target.isEmpty() && i >= 20 && next.equals(now)) return next;
            now = next;
        }
        return now;
    }

    private static TreeMap<String, String> describe(Set<Thread> after, Set<Thread> baseline) {
        TreeMap<String, String> out = new TreeMap<>();
        for (Thread t : after)
            if (!baseline.contains(t) && t.isAlive()) out.put(t.getName(), t.getState() + (t.isDaemon() ? " daemon" : ""));
        return out;
    }
}
