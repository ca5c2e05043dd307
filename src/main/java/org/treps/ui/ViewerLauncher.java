package org.treps.ui;

import java.awt.Component;
import java.util.ArrayList;
import java.util.List;
import org.treps.io.InputFiles;
import org.treps.model.CameraSettings;
import org.treps.model.NormalMap;
import org.treps.model.RgbaImage;
import org.treps.render.Lighting;
import org.treps.render.Shading;
import org.treps.render.viewer.CanvasViewer;
import org.treps.render.viewer.HeadCoupling;
import org.treps.render.viewer.Canvases;
import org.treps.render.viewer.LightControls;
import org.treps.render.viewer.LightSweep;
import org.treps.render.viewer.ViewerWindow;
import org.treps.render.viewer.Viewers;
import org.treps.track.CameraSettingsFile;
import org.treps.track.HeadTracker;

/**
 * Opens the render layer's Java 3D viewers on a tab's colour image and normal map: a window per
 * "View as", or the full-screen kiosk. The GUI only hands over the maps; lighting, orbit and keys
 * are the viewer's.
 */
final class ViewerLauncher {
    /** Period of the kiosk's automatic light sweep, as `treps kiosk` uses by default. */
    static final double SWEEP_SECONDS = 40;
    private final Component parent;
    private final List<ViewerWindow> open = new ArrayList<>();
    private volatile boolean sweeping;

    ViewerLauncher(Component parent) {
        this.parent = parent;
    }

    /** Builds first when the tab has no normal map yet, then opens the viewer. */
    void view(PaintingTab tab, Shading shading) {
        if (tab.normal() == null) tab.build(s -> show(tab, shading, false));
        else show(tab, shading, false);
    }

    /** @param window a true window (off-axis from the tracked eye), else the seed's tilt by the settings' painting rotation */
    void kiosk(PaintingTab tab, Shading shading, boolean window) {
        this.window = window;
        if (tab.normal() == null) tab.build(s -> show(tab, shading, true));
        else show(tab, shading, true);
    }

    private boolean window = true;

    private void show(PaintingTab tab, Shading shading, boolean kiosk) {
        try {
            // the tab's colour in effect and its lit preview's mode and varnish
            RgbaImage colour = tab.colour();
            NormalMap normals = tab.normal();
            CanvasViewer viewer = Viewers.create(shading, Canvases.onScreen(), colour, normals, tab.litLighting());
            String title = "TRePS - " + tab.painting().name() + " (" + label(shading) + ")";
            // F5 in the viewer writes a view state and a snapshot: never over the tab's painting, maps or chain; a refusal is a dialog
            InputFiles inputs = tab.inputs();
            java.util.function.Consumer<LightControls> setUp = controls -> {
                controls.setInputs(inputs);
                controls.setMessages(line -> UiLog.get().info(line));
                controls.setProblems(line -> java.awt.EventQueue.invokeLater(() -> ErrorDialogs.refuse(parent, line.replaceFirst("^treps: ", ""))));
            };
            ViewerWindow w;
            if (kiosk) {
                HeadTracker head = followHead(viewer);
                w = ViewerWindow.kiosk(viewer, title, "Following the visitor with camera " + head.settings().cameraIndex()
                        + "; without a camera the light sweeps by itself. Esc exits.", setUp);
                w.frame().addWindowListener(new java.awt.event.WindowAdapter() {
                    @Override public void windowClosed(java.awt.event.WindowEvent e) { head.close(); }
                });
            } else {
                double scale = Math.min(1280.0 / colour.width(), 800.0 / colour.height());
                w = ViewerWindow.open(viewer, title, Math.max(320, (int) (colour.width() * scale)), Math.max(240, (int) (colour.height() * scale)), setUp);
            }
            open.add(w);
            // a later build of the tab grows in this window too, until it closes
            tab.liveViewers().add(viewer);
            w.frame().addWindowListener(new java.awt.event.WindowAdapter() {
                @Override public void windowClosed(java.awt.event.WindowEvent e) { tab.liveViewers().remove(viewer); }
            });
        } catch (RuntimeException | LinkageError e) {
            tab.error(ErrorDialogs.show(parent, "opening the 3D viewer", e));
        }
    }

    /**
     * Drives the viewer from the head tracker on the calibrated camera; when the camera cannot be
     * opened (or fails later) the light sweeps slowly instead, so a gallery screen is never static.
     */
    private HeadTracker followHead(CanvasViewer viewer) {
        CameraSettings settings;
        try {
            settings = CameraSettingsFile.load(UiSettings.cameraSettingsFile());
        } catch (RuntimeException e) {
            settings = CameraSettings.defaults();
        }
        HeadTracker head = HeadTracker.forCamera(settings);
        java.awt.Component canvas = viewer.canvas();
        HeadCoupling how = window ? TrackedView.WINDOW : TrackedView.tiltCoupling(settings);
        boolean asWindow = window;
        viewer.setViewerOffsetSource(TrackedView.follow(head, e -> asWindow
                ? TrackedView.window(e, head.settings(), canvas.getHeight() / (double) Math.max(1, canvas.getWidth()))
                : TrackedView.tilt(e, head.settings())), how);
        head.addStopListener(reason -> java.awt.EventQueue.invokeLater(() -> {
            if (reason == null) return;
            UiLog.get().info("kiosk: " + reason + "; sweeping the light instead");
            viewer.handOver(null, how, LightSweep.ellipse(viewer.lighting().light(), SWEEP_SECONDS));
            sweeping = true;
        }));
        head.start();
        return head;
    }

    /** Whether the last kiosk fell back to the light sweep (no camera). */
    boolean sweeping() { return sweeping; }

    static String label(Shading s) {
        return switch (s) {
            case FLAT -> "Flat";
            case GOURAUD -> "Gouraud";
            case PHONG -> "Phong";
            case BLINN_PHONG -> "Blinn-Phong";
            case COOK_TORRANCE -> "Cook-Torrance";
        };
    }

    /** The viewer windows still open, newest last. */
    List<ViewerWindow> openWindows() {
        open.removeIf(w -> !w.frame().isDisplayable());
        return List.copyOf(open);
    }

    void closeAll() {
        for (ViewerWindow w : List.copyOf(open)) w.close();
        open.clear();
    }
}
