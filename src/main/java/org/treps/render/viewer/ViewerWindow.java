package org.treps.render.viewer;

import java.awt.BorderLayout;
import java.awt.CheckboxMenuItem;
import java.awt.Cursor;
import java.awt.Frame;
import java.awt.GraphicsDevice;
import java.awt.GraphicsEnvironment;
import java.awt.Label;
import java.awt.Menu;
import java.awt.MenuBar;
import java.awt.MenuItem;
import java.awt.MenuShortcut;
import org.treps.render.RenderMode;
import java.awt.Point;
import java.awt.Toolkit;
import java.awt.event.KeyEvent;
import java.awt.event.WindowAdapter;
import java.awt.event.WindowEvent;
import java.awt.image.BufferedImage;
import java.util.concurrent.CountDownLatch;
import java.util.function.Consumer;

/**
 * A plain AWT window around a viewer's Canvas3D (the render layer keeps out of Swing): a View menu with
 * Reset view, the light controls, Esc or closing the window ends it. Kiosk mode is full screen (exclusive where
 * the display allows, otherwise borderless over the whole screen) with the cursor hidden.
 */
public final class ViewerWindow {
    private final Frame frame;
    private final CanvasViewer viewer;
    /** Shows the viewer's frames scaled, or null: the viewer's own on-screen canvas shows them. */
    private final ScaledScreen scaled;
    private final CountDownLatch closed = new CountDownLatch(1);
    private LightControls controls;
    private Consumer<LightControls> setUp = controls -> {};
    private CheckboxMenuItem[] reliefItems = new CheckboxMenuItem[0];
    /** The kiosk's menu (it has no menu bar): F10 or the context-menu key opens it over the canvas. */
    private java.awt.PopupMenu kioskMenu;

    private ViewerWindow(Frame frame, CanvasViewer viewer, ScaledScreen scaled) {
        this.frame = frame;
        this.viewer = viewer;
        this.scaled = scaled;
    }

    /** The component the frames appear in and the keys and mouse go to. */
    private java.awt.Component surface() { return scaled != null ? scaled.component() : viewer.canvas(); }

    /** Opens {@code viewer} (built on {@link Canvases#onScreen()}) in a window of about {@code width x height}. */
    public static ViewerWindow open(CanvasViewer viewer, String title, int width, int height) {
        return open(viewer, title, width, height, controls -> {});
    }

    /**
     * As {@link #open(CanvasViewer, String, int, int)}; {@code setUp} configures the keys' controls (state file, inputs
     * F5 must not replace, where messages go) before the window shows, so that no key press finds them unset.
     */
    public static ViewerWindow open(CanvasViewer viewer, String title, int width, int height, Consumer<LightControls> setUp) {
        Frame frame = new Frame(title);
        ViewerWindow window = new ViewerWindow(frame, viewer, null);
        window.setUp = setUp;
        frame.setMenuBar(window.menus());
        frame.add(viewer.canvas(), BorderLayout.CENTER);
        frame.setSize(width, height);
        window.show();
        return window;
    }

    /** Full screen, cursor hidden, Esc exits; {@code notice} (may be null) shows along the bottom for a few seconds. */
    public static ViewerWindow kiosk(CanvasViewer viewer, String title, String notice) {
        return kiosk(viewer, title, notice, controls -> {});
    }

    /** As {@link #kiosk(CanvasViewer, String, String)}, with the controls set up before the window shows (see {@link #open}). */
    public static ViewerWindow kiosk(CanvasViewer viewer, String title, String notice, Consumer<LightControls> setUp) {
        return kiosk(viewer, null, title, notice, setUp);
    }

    /**
     * As {@link #kiosk(CanvasViewer, String, String, Consumer)}, the frames shown by {@code scaled} (an off-screen
     * viewer's, drawn smaller when late; null: the viewer's on-screen canvas). Closing the window stops {@code scaled}'s
     * drawing before the viewer closes.
     */
    public static ViewerWindow kiosk(CanvasViewer viewer, ScaledScreen scaled, String title, String notice, Consumer<LightControls> setUp) {
        Frame frame = new Frame(title);
        frame.setUndecorated(true);
        ViewerWindow window = new ViewerWindow(frame, viewer, scaled);
        window.setUp = setUp;
        java.awt.Component surface = window.surface();
        frame.add(surface, BorderLayout.CENTER);
        if (notice != null) {
            Label label = new Label(notice, Label.CENTER);
            frame.add(label, BorderLayout.SOUTH);
            Thread hide = new Thread(() -> {
                try {
                    Thread.sleep(6000);
                } catch (InterruptedException e) {
                    return;
                }
                java.awt.EventQueue.invokeLater(() -> { frame.remove(label); frame.validate(); });
            }, "treps-kiosk-notice");
            hide.setDaemon(true);
            hide.start();
        }
        Cursor blank = Toolkit.getDefaultToolkit().createCustomCursor(new BufferedImage(16, 16, BufferedImage.TYPE_INT_ARGB), new Point(), "none");
        frame.setCursor(blank);
        surface.setCursor(blank);
        GraphicsDevice screen = GraphicsEnvironment.getLocalGraphicsEnvironment().getDefaultScreenDevice();
        window.addKioskMenu();
        if (screen.isFullScreenSupported()) {
            frame.addWindowListener(window.closer());
            window.controls = LightControls.attach(viewer, surface, window::close);
            setUp.accept(window.controls);
            screen.setFullScreenWindow(frame);
        } else {
            frame.setBounds(screen.getDefaultConfiguration().getBounds());
            window.show();
        }
        surface.requestFocus();
        return window;
    }

    /** Mode and Varnish as a pop-up menu over the full-screen canvas, for staff with a keyboard. */
    private void addKioskMenu() {
        kioskMenu = new java.awt.PopupMenu("TRePS");
        kioskMenu.add(modeMenu());
        kioskMenu.add(varnishMenu());
        kioskMenu.add(roomLightItem());
        java.awt.Component surface = surface();
        surface.add(kioskMenu);
        surface.addKeyListener(new java.awt.event.KeyAdapter() {
            @Override public void keyPressed(KeyEvent e) {
                if (e.getKeyCode() == KeyEvent.VK_F10 || e.getKeyCode() == KeyEvent.VK_CONTEXT_MENU)
                    kioskMenu.show(surface, surface.getWidth() / 2, surface.getHeight() / 2);
            }
        });
    }

    private void show() {
        frame.addWindowListener(closer());
        controls = LightControls.attach(viewer, surface(), this::close);
        setUp.accept(controls);
        frame.addWindowListener(new WindowAdapter() {
            // a request made before the window is mapped can be lost (a loaded X server, no window manager), and then
            // the keys meant for the viewer went nowhere: ask again once it is open
            @Override public void windowOpened(WindowEvent e) {
                frame.toFront();
                surface().requestFocus();
            }
        });
        frame.setVisible(true);
        surface().requestFocus();
    }

    private WindowAdapter closer() {
        return new WindowAdapter() {
            @Override public void windowClosing(WindowEvent e) { close(); }
        };
    }

    private MenuBar menus() {
        MenuBar bar = new MenuBar();
        Menu view = new Menu("View");
        MenuItem reset = new MenuItem("Reset view", new MenuShortcut(KeyEvent.VK_R));
        reset.addActionListener(e -> viewer.resetView());
        MenuItem quit = new MenuItem("Close", new MenuShortcut(KeyEvent.VK_W));
        quit.addActionListener(e -> close());
        MenuItem save = new MenuItem("Save view state and snapshot (F5)");
        save.addActionListener(e -> controls.saveState());
        MenuItem restore = new MenuItem("Restore view state (F9)");
        restore.addActionListener(e -> controls.restoreState());
        view.add(reset);
        if (viewer.hasRelief()) {
            CheckboxMenuItem shadows = new CheckboxMenuItem("Shadows (H)", viewer.relief().shadows());
            shadows.addItemListener(e -> viewer.setRelief(viewer.reliefSetting().withShadows(shadows.getState())));
            CheckboxMenuItem occlusion = new CheckboxMenuItem("Ambient occlusion (O)", viewer.relief().occlusion());
            occlusion.addItemListener(e -> viewer.setRelief(viewer.reliefSetting().withOcclusion(occlusion.getState())));
            view.add(shadows);
            view.add(occlusion);
            reliefItems = new CheckboxMenuItem[] {shadows, occlusion};
            // the check marks follow the relief however it changes: the H and O keys, a restored view state
            viewer.addReliefListener(r -> java.awt.EventQueue.invokeLater(() -> {
                shadows.setState(r.shadows());   // setState fires no item event, so this does not loop
                occlusion.setState(r.occlusion());
            }));
        }
        view.add(roomLightItem());
        view.add(save);
        view.add(restore);
        view.addSeparator();
        view.add(quit);
        bar.add(view);
        bar.add(modeMenu());
        bar.add(varnishMenu());
        return bar;
    }

    private Menu modeMenu() {
        Menu mode = new Menu("Mode");
        for (RenderMode.Kind k : RenderMode.Kind.values()) {
            MenuItem item = new MenuItem(k.cliName());
            item.addActionListener(e -> controls.setMode(k));
            mode.add(item);
        }
        mode.addSeparator();
        MenuItem next = new MenuItem("Next mode (M)");
        next.addActionListener(e -> controls.nextMode());
        mode.add(next);
        return mode;
    }

    /** Room light on or off; its check mark follows the L key and the kiosk's option. */
    private CheckboxMenuItem roomLightItem() {
        CheckboxMenuItem item = new CheckboxMenuItem("Room light (L)", viewer.roomLight().on());
        item.addItemListener(e -> {
            if (item.getState() != viewer.roomLight().on()) controls.toggleRoomLight();
            item.setState(viewer.roomLight().on());   // refused (nothing measures the room): the mark stays off
        });
        viewer.roomLight().addListener(on -> java.awt.EventQueue.invokeLater(() -> item.setState(on)));
        return item;
    }

    /** The clear coat's live controls (the lit shaders draw it; flat and Gouraud ignore it). */
    private Menu varnishMenu() {
        Menu varnish = new Menu("Varnish");
        String[] labels = {"More gloss (V)", "Less gloss (B)", "Sharper coat (Y)", "Duller coat (U)", "No varnish"};
        Runnable[] actions = {() -> controls.varnishGloss(1), () -> controls.varnishGloss(-1),
                () -> controls.varnishSharpness(1), () -> controls.varnishSharpness(-1), () -> controls.varnishOff()};
        for (int i = 0; i < labels.length; i++) {
            MenuItem item = new MenuItem(labels[i]);
            Runnable action = actions[i];
            item.addActionListener(e -> action.run());
            varnish.add(item);
        }
        return varnish;
    }

    /** The kiosk's pop-up menu (null in a plain window), for tests. */
    public java.awt.PopupMenu kioskMenu() { return kioskMenu; }

    /** The keyboard and mouse controls of this window (mode, view state). */
    public LightControls controls() { return controls; }

    public Frame frame() { return frame; }

    /** The View menu's Shadows and Ambient occlusion items (empty without a height map), for tests. */
    public CheckboxMenuItem[] reliefItems() { return reliefItems.clone(); }

    public CanvasViewer viewer() { return viewer; }

    /** Closes the window and the viewer's universe; safe to call twice. */
    public void close() {
        if (closed.getCount() == 0) return;
        GraphicsDevice screen = GraphicsEnvironment.getLocalGraphicsEnvironment().getDefaultScreenDevice();
        if (screen.getFullScreenWindow() == frame) screen.setFullScreenWindow(null);
        if (scaled != null) {
            try {
                scaled.close();   // no frame may be under way while the universe goes
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
        }
        viewer.close();
        frame.dispose();
        closed.countDown();
    }

    /** Blocks until the window is closed. */
    public void awaitClose() throws InterruptedException { closed.await(); }
}
