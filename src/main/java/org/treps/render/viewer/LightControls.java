package org.treps.render.viewer;

import java.awt.event.KeyAdapter;
import java.awt.event.KeyEvent;
import java.awt.event.MouseEvent;
import java.awt.event.MouseMotionAdapter;
import java.util.List;
import org.treps.render.Light;
import org.treps.render.Lighting;

/**
 * Mouse and keyboard control of a viewer's light and material (docs/rendering.md lists the keys). Moving the
 * mouse without a button moves the first light over the canvas, the window mapped onto 0..1 as in the seed's
 * Fig. 4.6; dragging is left to the orbit behaviour.
 */
public final class LightControls {
    /** White, the seed's warm orange, a cool daylight blue. */
    static final List<double[]> COLOURS = List.of(new double[] {1, 1, 1}, new double[] {1.0, 0.72, 0.42}, new double[] {0.75, 0.85, 1.0});
    static final double Z_STEP = 0.05, MIN_Z = 0.02;

    private final CanvasViewer viewer;
    private final Runnable onEscape;
    private int colourIndex;

    private LightControls(CanvasViewer viewer, Runnable onEscape) {
        this.viewer = viewer;
        this.onEscape = onEscape;
    }

    /** Listens on the viewer's canvas; {@code onEscape} runs when Esc is pressed. */
    public static LightControls attach(CanvasViewer viewer, Runnable onEscape) {
        LightControls controls = new LightControls(viewer, onEscape);
        viewer.canvas().addMouseMotionListener(new MouseMotionAdapter() {
            @Override public void mouseMoved(MouseEvent e) { controls.moveTo(e.getX(), e.getY()); }
        });
        viewer.canvas().addKeyListener(new KeyAdapter() {
            @Override public void keyPressed(KeyEvent e) { controls.key(e.getKeyCode(), e.getKeyChar()); }
        });
        return controls;
    }

    void moveTo(int x, int y) {
        int w = Math.max(1, viewer.canvas().getWidth()), h = Math.max(1, viewer.canvas().getHeight());
        Light l = viewer.lighting().light();
        viewer.setLighting(viewer.lighting().withFirstLight(l.at((double) x / w, (double) y / h, l.z())));
    }

    void key(int code, char c) {
        Lighting l = viewer.lighting();
        Light light = l.light();
        switch (code) {
            case KeyEvent.VK_ESCAPE -> { onEscape.run(); return; }
            case KeyEvent.VK_R -> { viewer.resetView(); return; }
            case KeyEvent.VK_H -> { toggleShadows(viewer); return; }
            case KeyEvent.VK_O -> { toggleOcclusion(viewer); return; }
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
            case KeyEvent.VK_V -> l = l.withVarnish(l.varnish().withGloss(Math.min(1, round(l.varnish().gloss() + 0.1))));
            case KeyEvent.VK_B -> l = l.withVarnish(l.varnish().withGloss(Math.max(0, round(l.varnish().gloss() - 0.1))));
            case KeyEvent.VK_Y -> l = l.withVarnish(l.varnish().withRoughness(Math.max(0.01, l.varnish().roughness() / 1.25)));
            case KeyEvent.VK_U -> l = l.withVarnish(l.varnish().withRoughness(Math.min(1, l.varnish().roughness() * 1.25)));
            default -> {
                if (c == '+') l = l.withFirstLight(light.at(light.x(), light.y(), light.z() + Z_STEP));
                else if (c == '-') l = l.withFirstLight(light.at(light.x(), light.y(), Math.max(MIN_Z, light.z() - Z_STEP)));
                else return;
            }
        }
        viewer.setLighting(l);
    }

    /** Tenths stay tenths: 0.1 + 0.2 must not drift away from 0.3 after a few presses. */
    private static double round(double v) { return Math.round(v * 10) / 10.0; }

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
