package org.treps.render.viewer;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.awt.EventQueue;
import java.awt.Frame;
import java.awt.Point;
import java.awt.Rectangle;
import java.awt.Robot;
import java.awt.event.MouseEvent;
import java.awt.image.BufferedImage;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicReference;
import java.util.function.BooleanSupplier;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.treps.model.NormalMap;
import org.treps.model.RgbaImage;
import org.treps.render.Light;
import org.treps.render.Lighting;
import org.treps.render.Shading;

/** An off-screen viewer's real Java 3D frames drawn smaller and shown scaled in a window under Xvfb. */
class ScaledScreenTest {
    private static final int W = 640, H = 360;
    /**
     * The frame as shown at 0.7 of the window scores at least this against a full-size one on the noise painting:
     * measured 0.9776; the same small frame stretched without sharpening scores 0.9684, nearest-neighbour 0.8783.
     */
    private static final double BOUND_AT_0_7 = 0.97;
    private CanvasViewer viewer;
    private ScaledScreen screen;
    private Frame frame;
    private ViewerWindow window;

    @BeforeEach void display() {
        Assumptions.assumeTrue(Canvases.displayAvailable(), "needs an X display (run under xvfb-run)");
    }

    @AfterEach void close() throws Exception {
        if (window != null) EventQueue.invokeAndWait(window::close);
        if (screen != null) screen.close();
        if (frame != null) EventQueue.invokeAndWait(frame::dispose);
        if (viewer != null) viewer.close();
    }

    /** A 160x100 painting of coloured stripes, bumps in its normals. */
    private static CanvasViewer viewer() {
        int w = 160, h = 100;
        int[] argb = new int[w * h];
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++) argb[y * w + x] = 0xff000000 | (x * 255 / w) << 16 | ((x / 10 + y / 10) % 2 == 0 ? 200 : 60) << 8 | y * 255 / h;
        return Viewers.create(Shading.PHONG, Canvases.offScreen(W, H), new RgbaImage(w, h, argb), NormalMap.flat(w, h), Lighting.defaults());
    }

    private void show(ScaledScreen s) throws Exception {
        screen = s;
        EventQueue.invokeAndWait(() -> {
            frame = new Frame("scaled");
            frame.setUndecorated(true);
            frame.add(s.component());
            frame.setBounds(0, 0, W, H);
            frame.setVisible(true);
        });
    }

    private static void await(BooleanSupplier condition, String what) throws InterruptedException {
        long end = System.nanoTime() + TimeUnit.SECONDS.toNanos(20);
        while (!condition.getAsBoolean()) {
            if (System.nanoTime() > end) throw new AssertionError("not within 20 s: " + what);
            Thread.sleep(20);
        }
    }

    private BufferedImage screenshot() throws Exception {
        Point p = screen.component().getLocationOnScreen();
        return new Robot().createScreenCapture(new Rectangle(p.x, p.y, W, H));
    }

    @Test void aFixedScaleDrawsASmallerBufferAndFillsTheWindowWithIt() throws Exception {
        viewer = viewer();
        show(ScaledScreen.fixed(viewer, 0.5));
        await(() -> screen.framesShown() >= 1, "a frame shown");
        assertThat(viewer.canvas().getOffScreenBuffer().getWidth()).isEqualTo(W / 2);
        assertThat(viewer.canvas().getOffScreenBuffer().getHeight()).isEqualTo(H / 2);
        // the frame covers the window: the corners' quarters are lit, not the black background
        BufferedImage shot = screenshot();
        await(() -> {
            try {
                BufferedImage s = screenshot();
                return lit(s, W / 4, H / 2) && lit(s, 3 * W / 4, H / 2);
            } catch (Exception e) {
                throw new IllegalStateException(e);
            }
        }, "the scaled frame on screen at both sides, got " + shot.getRGB(W / 4, H / 2));
    }

    private static boolean lit(BufferedImage image, int x, int y) {
        int p = image.getRGB(x, y);
        return (p >> 16 & 0xff) + (p >> 8 & 0xff) + (p & 0xff) > 30;
    }

    @Test void framesShownAreWhatTheViewersFrameCounterReports() throws Exception {
        viewer = viewer();
        viewer.setLightSweep(LightSweep.ellipse(Light.white(0.3, 0.3, 0.6), 4));
        show(ScaledScreen.fixed(viewer, 0.5));
        await(() -> screen.framesShown() >= 5, "five frames of a sweep");
        long shown = screen.framesShown(), counted = FrameCounter.framesDrawn(viewer);
        assertThat(counted).isBetween(shown, shown + 2);   // read one after the other while frames come
    }

    @Test void aViewThatNeedsNoFramesGetsNone() throws Exception {
        viewer = viewer();
        show(ScaledScreen.fixed(viewer, 0.5));
        await(() -> screen.framesShown() >= 1, "the first frame");
        long before = screen.framesShown();
        viewer.setLighting(viewer.userLighting().withSpecular(0.7));   // a change wants one frame
        await(() -> screen.framesShown() > before, "a frame for the new lighting");
        assertThat(viewer.freeRuns()).isFalse();
    }

    @Test void lateFramesShrinkTheScaleAndARestingViewGetsAFullSizeFrame() throws Exception {
        viewer = viewer();
        viewer.setLightSweep(LightSweep.ellipse(Light.white(0.3, 0.3, 0.6), 4));
        // no frame can keep 10,000 fps: the scale goes down to its least
        show(ScaledScreen.auto(viewer, new RenderScale(10_000)));
        await(() -> screen.scale() == RenderScale.MIN, "the least scale while the light sweeps");
        assertThat(viewer.canvas().getOffScreenBuffer().getWidth()).isEqualTo((int) Math.round(W * RenderScale.MIN));
        viewer.setLightSweep(null);
        await(() -> screen.scale() == 1.0, "a full-size frame once the view rests");
        assertThat(viewer.canvas().getOffScreenBuffer().getWidth()).isEqualTo(W);
        // moving again: at once at the scale that kept time, not from full size
        long rested = screen.framesShown();
        viewer.setLightSweep(LightSweep.ellipse(Light.white(0.3, 0.3, 0.6), 4));
        await(() -> screen.framesShown() > rested, "a frame of the new sweep");
        assertThat(screen.scale()).isEqualTo(RenderScale.MIN);
    }

    /** A head that moves a little after every frame shown, as a tracker's events come: frames on demand, one after another. */
    private static final class MovingHead implements ViewerOffset.Notifying {
        private volatile Runnable changed = () -> {};
        private volatile double x;
        volatile boolean moving = true;

        @Override public ViewerOffset current() { return new ViewerOffset(x, 0.1, 1.5); }

        @Override public void whenChanged(Runnable c) { changed = c; }

        void frameShown() {
            if (!moving) return;
            x = x > 0.5 ? -0.5 : x + 0.01;
            changed.run();
        }
    }

    @Test void framesDrawnOnDemandFollowTheirOwnScaleAndFreeRunningOnesTheirs() throws Exception {
        viewer = viewer();
        viewer.setLightSweep(LightSweep.ellipse(Light.white(0.3, 0.3, 0.6), 4));
        // neither can keep its rate: each goes to its own least scale, the sweep's 0.4, the head's 0.6
        show(ScaledScreen.auto(viewer, new RenderScale(10_000), new RenderScale(10_000, 0.6)));
        await(() -> screen.scale() == RenderScale.MIN, "the free-running scale's least while the light sweeps");
        MovingHead head = new MovingHead();
        screen.onFrameShown((begun, shown, scale) -> head.frameShown());
        viewer.setLightSweep(null);
        viewer.setViewerOffsetSource(head, new HeadCoupling(20, true));
        assertThat(viewer.freeRuns()).isFalse();
        await(() -> Math.abs(screen.scale() - 0.6) < 1e-9, "the on-demand scale's least while the head moves");
        long moving = screen.framesShown();
        await(() -> screen.framesShown() > moving + 2 * RenderScale.WINDOW, "more frames of the moving head");
        assertThat(screen.scale()).isCloseTo(0.6, within(1e-9));
        head.moving = false;
        await(() -> screen.scale() == 1.0, "a full-size frame once the head rests");
    }

    @Test void theTrueWindowsEyeUsesTheWindowsAspectWhateverTheBuffer() throws Exception {
        viewer = viewer();
        viewer.setViewerOffsetSource(() -> new ViewerOffset(0, 0.5, 1.5), new HeadCoupling(20, true));
        show(ScaledScreen.fixed(viewer, 0.45));   // 288x162: rounding makes its aspect differ from the window's
        await(() -> screen.framesShown() >= 2, "frames with the offset");
        double canvasAspect = 100 / 160.0, windowAspect = (double) H / W;
        assertThat(viewer.relief().eye().y()).isCloseTo(0.5 + 0.25 * windowAspect / canvasAspect, within(1e-9));
    }

    @Test void aFullSizeFrameScoresOneAndAReducedOneLess() throws Exception {
        viewer = viewer();
        show(ScaledScreen.fixed(viewer, 1.0));
        await(() -> screen.framesShown() >= 1, "the first frame");
        assertThat(screen.quality().get(20, TimeUnit.SECONDS).ssim()).isCloseTo(1.0, within(1e-9));
        screen.close();
        show(ScaledScreen.fixed(viewer, 0.4));
        await(() -> screen.framesShown() >= 1, "the first reduced frame");
        ScaledScreen.Quality q = screen.quality().get(20, TimeUnit.SECONDS);
        assertThat(q.scale()).isEqualTo(0.4);
        assertThat(q.ssim()).isLessThan(0.999).isGreaterThan(0.3);
    }

    /** A 256x144 painting of seeded noise, bilinearly magnified on screen: detail at every scale, like brushwork. */
    private static CanvasViewer noiseViewer() {
        int w = 256, h = 144;
        java.util.Random r = new java.util.Random(21);
        int[] argb = new int[w * h];
        for (int i = 0; i < argb.length; i++) argb[i] = 0xff000000 | r.nextInt(1 << 24);
        return Viewers.create(Shading.PHONG, Canvases.offScreen(W, H), new RgbaImage(w, h, argb), NormalMap.flat(w, h), Lighting.defaults());
    }

    private static BufferedImage stretched(BufferedImage small, Object interpolation) {
        BufferedImage up = new BufferedImage(W, H, BufferedImage.TYPE_INT_RGB);
        java.awt.Graphics2D g = up.createGraphics();
        g.setRenderingHint(java.awt.RenderingHints.KEY_INTERPOLATION, interpolation);
        g.drawImage(small, 0, 0, W, H, null);
        g.dispose();
        return up;
    }

    private static BufferedImage copy(BufferedImage image) {
        BufferedImage c = new BufferedImage(image.getWidth(), image.getHeight(), BufferedImage.TYPE_INT_RGB);
        c.setRGB(0, 0, image.getWidth(), image.getHeight(), image.getRGB(0, 0, image.getWidth(), image.getHeight(), null, 0, image.getWidth()), 0, image.getWidth());
        return c;
    }

    @Test void aReducedFrameAsShownKeepsMoreOfTheFullFrameThanAPlainStretch() throws Exception {
        viewer = noiseViewer();
        show(ScaledScreen.fixed(viewer, 0.7));
        await(() -> screen.framesShown() >= 1, "the first reduced frame");
        BufferedImage onScreen = reducedFrameOnScreen();
        double shown = screen.quality().get(20, TimeUnit.SECONDS).ssim();
        screen.close();
        // the same view drawn by hand at the same two sizes, stretched the plain ways
        Canvases.resizeOffScreen(viewer.canvas(), (int) Math.round(W * 0.7), (int) Math.round(H * 0.7));
        BufferedImage small = copy(viewer.renderCurrentView());
        Canvases.resizeOffScreen(viewer.canvas(), W, H);
        BufferedImage full = copy(viewer.renderCurrentView());
        double nearest = org.treps.render.Ssim.of(stretched(small, java.awt.RenderingHints.VALUE_INTERPOLATION_NEAREST_NEIGHBOR), full);
        double bilinear = org.treps.render.Ssim.of(stretched(small, java.awt.RenderingHints.VALUE_INTERPOLATION_BILINEAR), full);
        assertThat(bilinear).as("a bilinear stretch against nearest").isGreaterThan(nearest + 0.02);
        assertThat(shown).as("the frame as shown (sharpened, stretched) against a plain bilinear stretch %.4f, nearest %.4f", bilinear, nearest)
                .isGreaterThan(bilinear + 0.005).isGreaterThanOrEqualTo(BOUND_AT_0_7);
        assertThat(nearest).isLessThan(BOUND_AT_0_7);
        assertThat(bilinear).as("the bound is one a plain bilinear stretch fails").isLessThan(BOUND_AT_0_7);
        // and what the check scores is what the X server shows: the sharpened frame, stretched (measured 0.9999; the plain stretch 0.978)
        BufferedImage sharpened = org.treps.render.Sharpen.of(small, new BufferedImage(small.getWidth(), small.getHeight(), BufferedImage.TYPE_INT_RGB));
        double likeSharpened = org.treps.render.Ssim.of(onScreen, stretched(sharpened, java.awt.RenderingHints.VALUE_INTERPOLATION_BILINEAR));
        double likePlain = org.treps.render.Ssim.of(onScreen, stretched(small, java.awt.RenderingHints.VALUE_INTERPOLATION_BILINEAR));
        assertThat(likeSharpened).as("the screen against the sharpened stretch (the plain one: %.4f)", likePlain).isGreaterThan(0.99).isGreaterThan(likePlain);
    }

    /** A screenshot of the window while it shows a reduced frame (before the rest's full-size one; one more is asked for if that came). */
    private BufferedImage reducedFrameOnScreen() throws Exception {
        for (int attempt = 0; attempt < 5; attempt++) {
            long before = screen.framesShown();
            if (screen.scale() < 1) {
                BufferedImage shot = screenshot();
                if (screen.framesShown() == before && screen.scale() < 1) return shot;
            }
            viewer.setLighting(viewer.userLighting());   // the same view, one more (reduced) frame of it
            await(() -> screen.framesShown() > before, "one more frame");
        }
        throw new AssertionError("no screenshot of a reduced frame in five tries");
    }

    @Test void aKioskWindowTakesTheMouseOnTheScaledSurfaceAndStopsTheDrawingBeforeTheViewerCloses() throws Exception {
        viewer = viewer();
        viewer.setLightSweep(LightSweep.ellipse(Light.white(0.3, 0.3, 0.6), 4));
        ScaledScreen s = ScaledScreen.fixed(viewer, 0.5);
        AtomicReference<ViewerWindow> w = new AtomicReference<>();
        EventQueue.invokeAndWait(() -> w.set(ViewerWindow.kiosk(viewer, s, "kiosk", null, c -> {})));
        window = w.get();
        screen = s;
        await(() -> s.framesShown() >= 3, "frames in the kiosk window");
        viewer.setLightSweep(null);
        java.awt.Component surface = s.component();
        EventQueue.invokeAndWait(() -> surface.dispatchEvent(new MouseEvent(surface, MouseEvent.MOUSE_MOVED, System.currentTimeMillis(), 0,
                surface.getWidth() / 4, surface.getHeight() / 2, 0, false)));
        assertThat(viewer.userLighting().light().x()).isCloseTo(0.25, within(0.01));
        EventQueue.invokeAndWait(window::close);
        assertThat(s.drawing()).as("the render thread after the window closed").isFalse();
        window = null;
        viewer = null;   // closed with the window
    }
}
