package org.treps.render.viewer;

import java.awt.event.KeyAdapter;
import java.awt.event.KeyEvent;
import java.awt.event.MouseEvent;
import java.awt.event.MouseMotionAdapter;
import java.nio.file.Path;
import java.util.List;
import java.util.function.Consumer;
import org.treps.io.InputFiles;
import org.treps.render.Light;
import org.treps.render.Lighting;
import org.treps.render.RenderMode;

/**
 * Mouse and keyboard control of a viewer's light and material (docs/rendering.md lists the keys). Moving the
 * mouse without a button moves the first light over the canvas, the window mapped onto 0..1 as in the seed's
 * Fig. 4.6; dragging is left to the orbit behaviour.
 */
public final class LightControls {
    /** White, the seed's warm orange, a cool daylight blue. */
    static final List<double[]> COLOURS = List.of(new double[] {1, 1, 1}, new double[] {1.0, 0.72, 0.42}, new double[] {0.75, 0.85, 1.0});
    static final double Z_STEP = 0.05, MIN_Z = 0.02;

    /** Where F5 saves the view state (and the snapshot beside it) and F9 reads it, unless set. */
    public static final Path DEFAULT_STATE_FILE = Path.of("treps-view.json");

    private final CanvasViewer viewer;
    /** Where the keys and the mouse come from, and whose size the mouse is read against: the viewer's canvas or a scaled screen's. */
    private final java.awt.Component surface;
    private final Runnable onEscape;
    private int colourIndex;
    private volatile Path stateFile = DEFAULT_STATE_FILE;
    private volatile Consumer<String> messages = System.err::println;
    /** Where a save or restore that failed is reported; the message sink unless set. */
    private volatile Consumer<String> problems;
    /** What the viewer shows, which F5 must never replace (io.InputFiles, as every command's outputs). */
    private volatile InputFiles inputs = InputFiles.NONE;

    private LightControls(CanvasViewer viewer, java.awt.Component surface, Runnable onEscape) {
        this.viewer = viewer;
        this.surface = surface;
        this.onEscape = onEscape;
    }

    /** Listens on the viewer's canvas; {@code onEscape} runs when Esc is pressed. */
    public static LightControls attach(CanvasViewer viewer, Runnable onEscape) {
        return attach(viewer, viewer.canvas(), onEscape);
    }

    /** Listens on {@code surface}, the component that shows the viewer's frames (a {@link ScaledScreen}'s). */
    public static LightControls attach(CanvasViewer viewer, java.awt.Component surface, Runnable onEscape) {
        LightControls controls = new LightControls(viewer, surface, onEscape);
        surface.addMouseMotionListener(new MouseMotionAdapter() {
            @Override public void mouseMoved(MouseEvent e) { controls.moveTo(e.getX(), e.getY()); }
        });
        surface.addKeyListener(new KeyAdapter() {
            @Override public void keyPressed(KeyEvent e) { controls.key(e.getKeyCode(), e.getKeyChar()); }
        });
        return controls;
    }

    /** The view-state file F5 and F9 use. */
    public void setStateFile(Path file) { stateFile = file; }

    public Path stateFile() { return stateFile; }

    /** Where the keys report what they did (saved files, a state that would not load). */
    public void setMessages(Consumer<String> sink) { messages = sink; }

    /** Where a refused or failed save or restore is reported, one line each (the GUI shows a dialog); else the message sink. */
    public void setProblems(Consumer<String> sink) { problems = sink; }

    /** The files the viewer was opened on (colour image, maps, painting, settings): F5 refuses to write over any of them. */
    public void setInputs(InputFiles files) { inputs = files; }

    private void problem(String line) {
        Consumer<String> p = problems;
        (p != null ? p : messages).accept(line);
    }

    void moveTo(int x, int y) {
        int w = Math.max(1, surface.getWidth()), h = Math.max(1, surface.getHeight());
        Lighting current = viewer.userLighting();
        Light l = current.light();
        if (l.directional()) {
            // RTIViewer's light ball: the window is the disc of directions seen from above, its edge the horizon
            double dx = 2.0 * x / w - 1, dy = 1 - 2.0 * y / h, r2 = dx * dx + dy * dy;
            if (r2 > MAX_BALL_RADIUS * MAX_BALL_RADIUS) { double k = MAX_BALL_RADIUS / Math.sqrt(r2); dx *= k; dy *= k; r2 = MAX_BALL_RADIUS * MAX_BALL_RADIUS; }
            viewer.setLighting(current.withFirstLight(l.at(dx, dy, Math.sqrt(1 - r2))));
        } else {
            viewer.setLighting(current.withFirstLight(l.at((double) x / w, (double) y / h, l.z())));
        }
    }

    /** The light ball stops short of the horizon (about 3 degrees up). */
    static final double MAX_BALL_RADIUS = 0.9986;

    /** Saves the view state to {@link #stateFile()} and a snapshot PNG beside it; refused (one line, nothing written) onto an input. */
    public void saveState() {
        Path file = stateFile;
        try {
            ViewState.of(viewer, viewer.shading()).save(file, viewer.snapshot(), inputs);
            messages.accept("treps: saved the view to " + file + " and " + ViewState.snapshotOf(file));
        } catch (RuntimeException e) {
            problem("treps: could not save the view: " + oneLine(e.getMessage()));
        }
    }

    /** Restores the view state from {@link #stateFile()}; a bad or missing file is reported, not thrown. */
    public void restoreState() {
        Path file = stateFile;
        try {
            ViewState state = ViewState.read(file);
            if (state.shading() != viewer.shading())
                messages.accept("treps: " + file + " was saved with " + state.shading() + "; this viewer runs " + viewer.shading()
                        + " (start it with --shader " + state.shading().cliName() + " for that)");
            if (state.lighting().lights().size() != viewer.userLighting().lights().size() && viewer.shading() != org.treps.render.Shading.GOURAUD) {
                messages.accept("treps: " + file + " has " + state.lighting().lights().size() + " light(s); this viewer was built for "
                        + viewer.userLighting().lights().size());
                return;
            }
            state.applyTo(viewer);
            messages.accept("treps: restored the view from " + file + " (" + state.lighting().mode().describe() + ")");
        } catch (RuntimeException e) {
            problem("treps: " + oneLine(e.getMessage()));
        }
    }

    /** A notice line stays one line whatever a message holds. */
    private static String oneLine(String message) { return String.valueOf(message).replaceAll("\\s*\\R\\s*", " "); }

    /** Switches to the next inspection mode. */
    public void nextMode() { setMode(viewer.userLighting().mode().kind().next()); }

    public void setMode(RenderMode.Kind kind) {
        Lighting l = viewer.userLighting();
        viewer.setLighting(l.withMode(l.mode().withKind(kind)));
    }

    /** The current mode's first (+1/-1) or second (+2/-2) parameter, one step. */
    void adjustMode(int which) {
        Lighting l = viewer.userLighting();
        RenderMode m = l.mode();
        int sign = which > 0 ? 1 : -1;
        boolean first = Math.abs(which) == 1;
        RenderMode next = switch (m.kind()) {
            case SPECULAR_ENHANCEMENT -> first
                    ? m.withSpecularEnhancement(m.seDiffuse(), m.seSpecular(), Math.max(1, Math.min(1000, m.seExponent() * (sign > 0 ? 1.25 : 0.8))))
                    : m.withSpecularEnhancement(m.seDiffuse(), Math.max(0, m.seSpecular() + 0.1 * sign), m.seExponent());
            case DIFFUSE_GAIN -> first ? m.withGain(Math.max(0, m.gain() + 0.5 * sign)) : m;
            case RAKING -> first ? m.withRaking(m.rakingElevation(), m.rakingAzimuth() + 15 * sign)
                    : m.withRaking(Math.max(1, Math.min(89, m.rakingElevation() + sign)), m.rakingAzimuth());
            case UNSHARP -> first ? m.withUnsharp(Math.max(0, m.unsharpGain() + 0.5 * sign), m.unsharpRadius())
                    : m.withUnsharp(m.unsharpGain(), Math.max(1, Math.min(RenderMode.MAX_UNSHARP_RADIUS, m.unsharpRadius() + sign)));
            default -> m;
        };
        viewer.setLighting(l.withMode(next));
    }

    void key(int code, char c) {
        Lighting l = viewer.userLighting();
        Light light = l.light();
        switch (code) {
            case KeyEvent.VK_ESCAPE -> { onEscape.run(); return; }
            case KeyEvent.VK_R -> { viewer.resetView(); return; }
            case KeyEvent.VK_M -> { nextMode(); return; }
            case KeyEvent.VK_OPEN_BRACKET -> { adjustMode(-1); return; }
            case KeyEvent.VK_CLOSE_BRACKET -> { adjustMode(1); return; }
            case KeyEvent.VK_COMMA -> { adjustMode(-2); return; }
            case KeyEvent.VK_PERIOD -> { adjustMode(2); return; }
            case KeyEvent.VK_F5 -> { saveState(); return; }
            case KeyEvent.VK_F9 -> { restoreState(); return; }
            case KeyEvent.VK_H -> { toggleShadows(viewer); return; }
            case KeyEvent.VK_O -> { toggleOcclusion(viewer); return; }
            case KeyEvent.VK_L -> { toggleRoomLight(); return; }
            case KeyEvent.VK_PAGE_UP, KeyEvent.VK_ADD, KeyEvent.VK_PLUS, KeyEvent.VK_EQUALS -> l = l.withFirstLight(light.at(light.x(), light.y(), light.z() + Z_STEP));
            case KeyEvent.VK_PAGE_DOWN, KeyEvent.VK_SUBTRACT, KeyEvent.VK_MINUS ->
                    l = l.withFirstLight(light.at(light.x(), light.y(), Math.max(MIN_Z, light.z() - Z_STEP)));
            case KeyEvent.VK_C -> {
                double[] rgb = COLOURS.get(colourIndex = (colourIndex + 1) % COLOURS.size());
                l = l.withFirstLight(light.withColour(rgb[0], rgb[1], rgb[2]));
            }
            case KeyEvent.VK_W -> l = l.withSpecular(l.specular() + 0.1);
            case KeyEvent.VK_S -> l = l.withSpecular(Math.max(0, l.specular() - 0.1));
            case KeyEvent.VK_Q -> l = l.withShininess(Math.min(1000, l.shininess() * 1.25));
            case KeyEvent.VK_A -> l = l.withShininess(Math.max(1, l.shininess() / 1.25));
            case KeyEvent.VK_E -> l = l.withBumpStrength(l.bumpStrength() + 0.25);
            case KeyEvent.VK_D -> l = l.withBumpStrength(Math.max(0, l.bumpStrength() - 0.25));
            // the varnish: V more gloss, B less; Y a sharper coat, U a duller one
            case KeyEvent.VK_V -> l = glossier(l, 1);
            case KeyEvent.VK_B -> l = glossier(l, -1);
            case KeyEvent.VK_Y -> l = sharper(l, 1);
            case KeyEvent.VK_U -> l = sharper(l, -1);
            default -> {
                if (c == '+') l = l.withFirstLight(light.at(light.x(), light.y(), light.z() + Z_STEP));
                else if (c == '-') l = l.withFirstLight(light.at(light.x(), light.y(), Math.max(MIN_Z, light.z() - Z_STEP)));
                else return;
            }
        }
        viewer.setLighting(l);
    }

    /** The varnish gloss one step (0.1) up (+1) or down (-1), within 0..1: the V and B keys and the Varnish menu. */
    public void varnishGloss(int sign) { viewer.setLighting(glossier(viewer.userLighting(), sign)); }

    /** The coat sharper (+1, roughness / 1.25) or duller (-1, x 1.25): the Y and U keys and the Varnish menu. */
    public void varnishSharpness(int sign) { viewer.setLighting(sharper(viewer.userLighting(), sign)); }

    /** No coat at all (the Varnish menu). */
    public void varnishOff() {
        Lighting l = viewer.userLighting();
        viewer.setLighting(l.withVarnish(l.varnish().withGloss(0)));
    }

    private static Lighting glossier(Lighting l, int sign) {
        return l.withVarnish(l.varnish().withGloss(Math.max(0, Math.min(1, round(l.varnish().gloss() + 0.1 * sign)))));
    }

    private static Lighting sharper(Lighting l, int sign) {
        double m = l.varnish().roughness();
        return l.withVarnish(l.varnish().withRoughness(sign > 0 ? Math.max(0.01, m / 1.25) : Math.min(1, m * 1.25)));
    }

    /** Tenths stay tenths: 0.1 + 0.2 must not drift away from 0.3 after a few presses. */
    private static double round(double v) { return Math.round(v * 10) / 10.0; }

    /** The room's light on or off (the L key, View ▸ Room light); says why when nothing measures the room. */
    public void toggleRoomLight() {
        RoomLightSwitch room = viewer.roomLight();
        if (!room.attached() && !room.on()) {
            messages.accept("treps: no room light here: it is measured by the camera (treps kiosk, or view with --camera or --replay)");
            return;
        }
        room.setOn(!room.on());
        messages.accept("treps: room light " + (room.on() ? "on" : "off"));
    }

    /** Shadows on or off (the H key; the View menu sets them); nothing shows without a height map. */
    static void toggleShadows(CanvasViewer viewer) {
        org.treps.render.Relief r = viewer.relief();
        viewer.setRelief(viewer.reliefSetting().withShadows(!r.shadows()));
    }

    /** Ambient occlusion on or off (the O key). */
    static void toggleOcclusion(CanvasViewer viewer) {
        org.treps.render.Relief r = viewer.relief();
        viewer.setRelief(viewer.reliefSetting().withOcclusion(!r.occlusion()));
    }
}
