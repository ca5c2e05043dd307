package org.treps.render;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.EventQueue;
import java.awt.Point;
import java.awt.Rectangle;
import java.awt.Robot;
import java.awt.event.KeyEvent;
import java.awt.event.MouseEvent;
import java.awt.image.BufferedImage;
import java.util.concurrent.atomic.AtomicReference;
import org.jogamp.java3d.Transform3D;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.treps.model.RgbaImage;
import org.treps.render.viewer.CanvasViewer;
import org.treps.render.viewer.Canvases;
import org.treps.render.viewer.FrameCounter;
import org.treps.render.viewer.HeadCoupling;
import org.treps.render.viewer.ViewerOffset;
import org.treps.render.viewer.ViewerWindow;
import org.treps.render.viewer.Viewers;

/** The on-screen viewer window under Xvfb: a screenshot shows a lit canvas, the keys and mouse do their jobs. */
class ViewerWindowTest {
    private ViewerWindow window;

    @BeforeEach void open() throws Exception {
        Assumptions.assumeTrue(org.treps.render.viewer.Canvases.displayAvailable(), "needs an X display (run under xvfb-run)");
        RgbaImage colour = TestSurfaces.painting(160, 100, 31);
        var normals = TestSurfaces.bumpy(160, 100, 32);
        AtomicReference<ViewerWindow> w = new AtomicReference<>();
        EventQueue.invokeAndWait(() -> {
            CanvasViewer viewer = Viewers.create(Shading.PHONG, Canvases.onScreen(), colour, normals, Lighting.defaults().withBumpStrength(3));
            w.set(ViewerWindow.open(viewer, "test", 480, 300));
        });
        window = w.get();
    }

    @AfterEach void close() throws Exception {
        if (window != null) EventQueue.invokeAndWait(window::close);
    }

    private BufferedImage screenshot() throws Exception {
        var canvas = window.viewer().canvas();
        Point p = canvas.getLocationOnScreen();
        return new Robot().createScreenCapture(new Rectangle(p.x, p.y, canvas.getWidth(), canvas.getHeight()));
    }

    /** Waits up to 15 s for Java 3D's first frames (before them the canvas is black or AWT grey, uniform). */
    private BufferedImage litScreenshot() throws Exception {
        BufferedImage shot = screenshot();
        for (int i = 0; i < 150 && stats(shot)[1] < 8; i++) {
            Thread.sleep(100);
            shot = screenshot();
        }
        return shot;
    }

    /** Mean and standard deviation of the green channel. */
    private static double[] stats(BufferedImage image) {
        double sum = 0, sq = 0;
        int n = image.getWidth() * image.getHeight();
        for (int y = 0; y < image.getHeight(); y++)
            for (int x = 0; x < image.getWidth(); x++) {
                int g = image.getRGB(x, y) >> 8 & 0xff;
                sum += g;
                sq += g * g;
            }
        double mean = sum / n;
        return new double[] {mean, Math.sqrt(Math.max(0, sq / n - mean * mean))};
    }

    /**
     * Issue 14: a live build's normals are written into the on-screen viewer's normal texture in place
     * (CanvasViewer#showGrowing); the window must show them, and the finished maps (here the first ones again)
     * must bring back exactly the picture the viewer opened with.
     */
    @Test void newNormalsWrittenInPlaceReachTheScreenAndTheFinishedMapsRestoreTheFirstPicture() throws Exception {
        BufferedImage first = litScreenshot();
        RgbaImage colour = TestSurfaces.painting(160, 100, 31);
        window.viewer().showGrowing(colour, org.treps.model.NormalMap.flat(160, 100));
        BufferedImage grown = screenshot();
        for (int i = 0; i < 150 && differing(grown, first) == 0; i++) {
            Thread.sleep(100);   // polls the screen, as litScreenshot does: Java 3D draws on its own thread
            grown = screenshot();
        }
        assertThat(differing(grown, first)).as("pixels changed by the new normals").isPositive();
        window.viewer().setMaps(colour, TestSurfaces.bumpy(160, 100, 32));
        BufferedImage back = screenshot();
        for (int i = 0; i < 150 && differing(back, first) != 0; i++) {
            Thread.sleep(100);
            back = screenshot();
        }
        assertThat(differing(back, first)).as("pixels that differ from the first picture after the finished maps").isZero();
    }

    private static int differing(BufferedImage a, BufferedImage b) {
        int n = 0;
        for (int y = 0; y < a.getHeight(); y++)
            for (int x = 0; x < a.getWidth(); x++) if (a.getRGB(x, y) != b.getRGB(x, y)) n++;
        return n;
    }

    @Test void showsALitCanvasNeitherBlackNorFlat() throws Exception {
        BufferedImage shot = litScreenshot();
        double[] s = stats(shot);
        if (s[0] < 20 || s[1] < 8) ImageComparison.write("viewer-screenshot", Java3DViewerTest.toRgba(shot), Java3DViewerTest.toRgba(shot));
        assertThat(s[0]).as("mean brightness").isGreaterThan(20);
        assertThat(s[1]).as("brightness spread").isGreaterThan(8);
    }

    @Test void keyRRestoresTheInitialView() throws Exception {
        litScreenshot();
        CanvasViewer viewer = window.viewer();
        Transform3D moved = viewer.viewTransform();
        Transform3D turn = new Transform3D();
        turn.rotY(0.4);
        moved.mul(turn);
        viewer.setViewTransform(moved);
        assertThat(viewer.viewTransform().epsilonEquals(viewer.homeTransform(), 1e-6)).isFalse();
        EventQueue.invokeAndWait(() -> {
            var canvas = viewer.canvas();
            canvas.dispatchEvent(new KeyEvent(canvas, KeyEvent.KEY_PRESSED, System.currentTimeMillis(), 0, KeyEvent.VK_R, 'r'));
        });
        assertThat(viewer.viewTransform().epsilonEquals(viewer.homeTransform(), 1e-6)).isTrue();
    }

    @Test void theViewMenusCheckMarksFollowTheShadowAndOcclusionKeys() throws Exception {
        RgbaImage colour = TestSurfaces.painting(96, 72, 5);
        var heights = ReliefScenes.blobs(96, 72, 6);
        var normals = ReliefScenes.normals(heights, 8);
        AtomicReference<ViewerWindow> w = new AtomicReference<>();
        EventQueue.invokeAndWait(() -> w.set(ViewerWindow.open(Viewers.create(Shading.PHONG, Canvases.onScreen(), colour, normals,
                ReliefMaps.bake(heights, 8), Relief.DEFAULT, Lighting.defaults(), n -> {}), "relief", 320, 240)));
        ViewerWindow relief = w.get();
        try {
            var items = relief.reliefItems();
            assertThat(items).hasSize(2);
            assertThat(items[0].getState()).isTrue();
            assertThat(items[1].getState()).isTrue();
            var canvas = relief.viewer().canvas();
            key(canvas, KeyEvent.VK_H, 'h');
            EventQueue.invokeAndWait(() -> { });   // the menu follows on the event queue, after the key
            assertThat(relief.viewer().reliefSetting().shadows()).isFalse();
            assertThat(items[0].getState()).as("Shadows item after H").isFalse();
            assertThat(items[1].getState()).as("Ambient occlusion item after H").isTrue();
            key(canvas, KeyEvent.VK_O, 'o');
            EventQueue.invokeAndWait(() -> { });
            assertThat(items[1].getState()).as("Ambient occlusion item after O").isFalse();
            key(canvas, KeyEvent.VK_H, 'h');
            EventQueue.invokeAndWait(() -> { });
            assertThat(items[0].getState()).as("Shadows item after a second H").isTrue();
        } finally {
            EventQueue.invokeAndWait(relief::close);
        }
    }

    /**
     * A key pressed on the window just opened, as its listeners hear it, on the event thread. Dispatched to the
     * canvas instead, AWT holds a key back while the new window's focus change is still under way and delivers
     * it after the check that follows.
     */
    private static void key(java.awt.Component c, int code, char ch) throws Exception {
        EventQueue.invokeAndWait(() -> {
            KeyEvent e = new KeyEvent(c, KeyEvent.KEY_PRESSED, System.currentTimeMillis(), 0, code, ch);
            for (java.awt.event.KeyListener l : c.getKeyListeners()) l.keyPressed(e);
        });
    }

    @Test void theMouseMovesTheLightAndTheKeysRaiseIt() throws Exception {
        litScreenshot();
        CanvasViewer viewer = window.viewer();
        double z = viewer.lighting().light().z();
        EventQueue.invokeAndWait(() -> {
            var c = viewer.canvas();
            c.dispatchEvent(new MouseEvent(c, MouseEvent.MOUSE_MOVED, System.currentTimeMillis(), 0, c.getWidth() * 3 / 4, c.getHeight() / 4, 0, false));
            c.dispatchEvent(new KeyEvent(c, KeyEvent.KEY_PRESSED, System.currentTimeMillis(), 0, KeyEvent.VK_PAGE_UP, KeyEvent.CHAR_UNDEFINED));
        });
        Light l = viewer.lighting().light();
        assertThat(l.x()).isCloseTo(0.75, org.assertj.core.data.Offset.offset(0.02));
        assertThat(l.y()).isCloseTo(0.25, org.assertj.core.data.Offset.offset(0.02));
        assertThat(l.z()).isGreaterThan(z);
    }

    @Test void aHeadOffsetTiltsTheCanvasAndRecentringUndoesIt() throws Exception {
        litScreenshot();
        CanvasViewer viewer = window.viewer();
        BufferedImage centred = screenshot();
        viewer.setViewerOffsetSource(() -> new ViewerOffset(1, 0), new HeadCoupling(30, false));
        BufferedImage tilted = screenshot();
        for (int i = 0; i < 100 && meanDifference(centred, tilted) <= 2; i++) {   // a loaded machine may take a while to draw
            Thread.sleep(100);
            tilted = screenshot();
        }
        assertThat(viewer.lighting().viewerX()).isGreaterThan(0.5);
        assertThat(meanDifference(centred, tilted)).as("the tilted view differs").isGreaterThan(2);
        viewer.setViewerOffsetSource(null, HeadCoupling.DEFAULT);
        assertThat(viewer.lighting().viewerX()).isEqualTo(0.5);
    }

    /**
     * A source that says when it has a new offset (the kiosk's tracker) is drawn on each change instead of being polled
     * by a free-running view: each offset it announces reaches the view and a frame is drawn after it. A light sweep
     * makes the view free-run again, and a polled source does too.
     */
    @Test void aNotifyingSourceIsDrawnOnEachChangeAndTheViewFreeRunsOnlyWhenItMust() throws Exception {
        litScreenshot();
        CanvasViewer viewer = window.viewer();
        AtomicReference<ViewerOffset> head = new AtomicReference<>(ViewerOffset.CENTRE);
        AtomicReference<Runnable> tell = new AtomicReference<>();
        viewer.setViewerOffsetSource(new ViewerOffset.Notifying() {
            @Override public ViewerOffset current() { return head.get(); }
            @Override public void whenChanged(Runnable changed) { tell.set(changed); }
        }, new HeadCoupling(30, false));
        assertThat(viewer.freeRuns()).isFalse();
        assertThat(tell.get()).as("the viewer listens to the source").isNotNull();
        for (int i = 1; i <= 5; i++) {
            ViewerOffset o = new ViewerOffset(i / 5.0, -i / 10.0);
            long before = FrameCounter.framesDrawn(viewer);
            head.set(o);
            tell.get().run();
            long deadline = System.nanoTime() + 20_000_000_000L;   // a loaded machine may take a while to draw
            while ((!viewer.appliedOffset().equals(o) || FrameCounter.framesDrawn(viewer) <= before) && System.nanoTime() < deadline)
                Thread.sleep(5);
            assertThat(viewer.appliedOffset()).isEqualTo(o);
            assertThat(FrameCounter.framesDrawn(viewer)).as("a frame drawn after change %d", i).isGreaterThan(before);
        }
        assertThat(viewer.offsetChanges()).isEqualTo(5);
        viewer.setLightSweep(t -> viewer.lighting().light());
        assertThat(viewer.freeRuns()).as("a sweep moves every frame").isTrue();
        viewer.setLightSweep(null);
        assertThat(viewer.freeRuns()).isFalse();
        viewer.setViewerOffsetSource(head::get, new HeadCoupling(30, false));
        assertThat(viewer.freeRuns()).as("a polled source").isTrue();
    }

    /** The Varnish menu of the window and of the kiosk's pop-up menu (F10) put a coat on and take it off. */
    @Test void theVarnishMenusChangeTheCoatLive() throws Exception {
        CanvasViewer viewer = window.viewer();
        java.awt.Menu varnish = menu(window.frame().getMenuBar(), "Varnish");
        EventQueue.invokeAndWait(() -> { for (int i = 0; i < 3; i++) fire(item(varnish, "More gloss (V)")); });
        assertThat(viewer.userLighting().varnish().gloss()).isEqualTo(0.3);
        EventQueue.invokeAndWait(() -> fire(item(varnish, "Sharper coat (Y)")));
        assertThat(viewer.userLighting().varnish().roughness()).isLessThan(Varnish.DEFAULT_ROUGHNESS);
        EventQueue.invokeAndWait(() -> fire(item(varnish, "No varnish")));
        assertThat(viewer.userLighting().varnish().gloss()).isEqualTo(0.0);
        assertThat(window.kioskMenu()).as("a plain window has a menu bar instead").isNull();

        AtomicReference<ViewerWindow> kiosk = new AtomicReference<>();
        EventQueue.invokeAndWait(() -> kiosk.set(ViewerWindow.kiosk(Viewers.create(Shading.PHONG, Canvases.onScreen(),
                TestSurfaces.painting(160, 100, 31), TestSurfaces.bumpy(160, 100, 32), Lighting.defaults()), "kiosk", null)));
        try {
            java.awt.PopupMenu popup = kiosk.get().kioskMenu();
            assertThat(popup).isNotNull();
            CanvasViewer k = kiosk.get().viewer();
            EventQueue.invokeAndWait(() -> {
                fire(item(menu(popup, "Mode"), "raking"));
                fire(item(menu(popup, "Varnish"), "More gloss (V)"));
                // F10 opens the pop-up over the canvas (its items are what is under test; showing must not throw)
                k.canvas().getKeyListeners()[k.canvas().getKeyListeners().length - 1].keyPressed(
                        new KeyEvent(k.canvas(), KeyEvent.KEY_PRESSED, 0, 0, KeyEvent.VK_F10, KeyEvent.CHAR_UNDEFINED));
            });
            assertThat(k.userLighting().mode().kind()).isEqualTo(RenderMode.Kind.RAKING);
            assertThat(k.userLighting().varnish().gloss()).isEqualTo(0.1);
        } finally {
            EventQueue.invokeAndWait(kiosk.get()::close);
        }
    }

    /** The L key and View ▸ Room light switch the room's light on and off, and the check mark follows the key. */
    @Test void theRoomLightKeyAndMenuItemSwitchTheRoomsLight() throws Exception {
        CanvasViewer viewer = window.viewer();
        java.util.List<String> said = new java.util.concurrent.CopyOnWriteArrayList<>();
        window.controls().setMessages(said::add);
        var canvas = viewer.canvas();
        java.awt.CheckboxMenuItem item = (java.awt.CheckboxMenuItem) item(menu(window.frame().getMenuBar(), "View"), "Room light (L)");
        key(canvas, KeyEvent.VK_L, 'l');
        assertThat(viewer.roomLight().on()).as("nothing measures the room: L refuses").isFalse();
        assertThat(said).singleElement().asString().contains("no room light here");

        // a lamp at the painting's left, warm; what the kiosk's meter would hand in
        viewer.roomLight().attach();
        viewer.roomLight().show(new org.treps.model.RoomLight(java.util.List.of(
                new org.treps.model.RoomLight.Lamp(-0.6, 0.0, 0.8, 1.0, 0.7, 0.4, 0.01)), 0.02, 0.02, 0.02));
        assertThat(viewer.lighting()).as("off: the estimate changes nothing").isEqualTo(viewer.userLighting());
        key(canvas, KeyEvent.VK_L, 'l');
        EventQueue.invokeAndWait(() -> { });   // the check mark follows on the event queue
        assertThat(viewer.roomLight().on()).isTrue();
        assertThat(item.getState()).as("the menu's mark after L").isTrue();
        var light = viewer.lighting().light();
        assertThat(light.directional()).isTrue();
        assertThat(new double[] {light.x(), light.y(), light.z(), light.red(), light.green(), light.blue()})
                .containsExactly(new double[] {-0.6, 0, 0.8, 1.0, 0.7, 0.4}, org.assertj.core.data.Offset.offset(1e-9));
        assertThat(viewer.userLighting()).as("the user's own lighting is kept underneath").isEqualTo(Lighting.defaults().withBumpStrength(3));

        EventQueue.invokeAndWait(() -> {   // the user unticks the item
            item.setState(false);
            for (var l : item.getItemListeners())
                l.itemStateChanged(new java.awt.event.ItemEvent(item, java.awt.event.ItemEvent.ITEM_STATE_CHANGED, item, java.awt.event.ItemEvent.DESELECTED));
        });
        assertThat(viewer.roomLight().on()).isFalse();
        assertThat(viewer.lighting().lights()).as("off: the user's light again").isEqualTo(viewer.userLighting().lights());
    }

    private static java.awt.Menu menu(java.awt.MenuBar bar, String label) {
        for (int i = 0; i < bar.getMenuCount(); i++) if (bar.getMenu(i).getLabel().equals(label)) return bar.getMenu(i);
        throw new AssertionError("no menu " + label);
    }

    private static java.awt.Menu menu(java.awt.Menu parent, String label) {
        return (java.awt.Menu) item(parent, label);
    }

    private static java.awt.MenuItem item(java.awt.Menu menu, String label) {
        for (int i = 0; i < menu.getItemCount(); i++) if (label.equals(menu.getItem(i).getLabel())) return menu.getItem(i);
        throw new AssertionError("no item " + label + " in " + menu.getLabel());
    }

    /** What choosing the item does: its listeners hear an action event. */
    private static void fire(java.awt.MenuItem item) {
        for (var l : item.getActionListeners()) l.actionPerformed(new java.awt.event.ActionEvent(item, java.awt.event.ActionEvent.ACTION_PERFORMED, item.getLabel()));
    }

    private static double meanDifference(BufferedImage a, BufferedImage b) {
        double sum = 0;
        for (int y = 0; y < a.getHeight(); y++)
            for (int x = 0; x < a.getWidth(); x++)
                sum += Math.abs((a.getRGB(x, y) >> 8 & 0xff) - (b.getRGB(x, y) >> 8 & 0xff));
        return sum / (a.getWidth() * a.getHeight());
    }

}
