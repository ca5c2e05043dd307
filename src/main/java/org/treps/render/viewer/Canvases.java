package org.treps.render.viewer;

import java.awt.GraphicsConfiguration;
import java.awt.image.BufferedImage;
import org.jogamp.java3d.Canvas3D;
import org.jogamp.java3d.ImageComponent;
import org.jogamp.java3d.ImageComponent2D;
import org.jogamp.java3d.Screen3D;
import org.jogamp.java3d.utils.universe.SimpleUniverse;

/** Makes the AWT {@link Canvas3D}s the viewers draw on (Java 3D needs an X display for both kinds). */
public final class Canvases {
    /** Java 3D's default pixel pitch, 90 dpi. */
    private static final double METRES_PER_PIXEL = 0.0254 / 90;

    /** The configuration every canvas gets, chosen once per screen device (see {@link #preferredConfiguration()}). */
    private static GraphicsConfiguration preferred;

    private Canvases() {}

    /**
     * Java 3D's preferred configuration for the default screen, chosen once and shared by every canvas. Choosing
     * one (SimpleUniverse.getPreferredConfiguration) costs a full second each time on JOGL 2.6 under X: the JOGL
     * pipeline opens a dialog to query the pixel formats and then waits out its fixed 1000 ms timeout
     * (JoglPipeline.WAIT_TIME), because the capabilities chooser never reports back here; it also files every new
     * configuration in Canvas3D's static table, which only grows. One choice per device gives the same canvases.
     */
    static synchronized GraphicsConfiguration preferredConfiguration() {
        java.awt.GraphicsDevice screen = java.awt.GraphicsEnvironment.getLocalGraphicsEnvironment().getDefaultScreenDevice();
        if (preferred == null || preferred.getDevice() != screen) preferred = SimpleUniverse.getPreferredConfiguration();
        return preferred;
    }

    /**
     * Whether a Canvas3D can be made here: AWT is not headless and, on X11 systems, DISPLAY is set (with
     * -Djava.awt.headless=false, as the tests run, AWT does not notice a missing X server until it fails).
     */
    public static boolean displayAvailable() {
        if (java.awt.GraphicsEnvironment.isHeadless()) return false;
        String os = System.getProperty("os.name", "").toLowerCase(java.util.Locale.ROOT);
        boolean x11 = !os.contains("win") && !os.contains("mac");
        return !x11 || System.getenv("DISPLAY") != null || System.getenv("WAYLAND_DISPLAY") != null;
    }

    /** A canvas to put in a window. */
    public static Canvas3D onScreen() {
        return new Canvas3D(preferredConfiguration());
    }

    /**
     * A canvas that renders into a {@code width x height} image. Its screen is given the size and pitch of a real
     * display: Java 3D scales clip distances by the physical screen width, so a screen the size of a small image
     * would clip the whole scene away.
     */
    public static Canvas3D offScreen(int width, int height) {
        GraphicsConfiguration gc = preferredConfiguration();
        Canvas3D canvas = new OffScreenCanvas(gc);
        Screen3D screen = canvas.getScreen3D();
        java.awt.Rectangle bounds = gc.getBounds();
        int sw = Math.max(bounds.width, width), sh = Math.max(bounds.height, height);
        screen.setSize(sw, sh);
        screen.setPhysicalScreenWidth(METRES_PER_PIXEL * sw);
        screen.setPhysicalScreenHeight(METRES_PER_PIXEL * sh);
        resizeOffScreen(canvas, width, height);
        return canvas;
    }

    /**
     * Gives an off-screen canvas from {@link #offScreen} a new {@code width x height} buffer, between frames (no frame
     * may be under way). Within the screen size it was made for, so that its clip distances stay those of that screen.
     */
    static void resizeOffScreen(Canvas3D canvas, int width, int height) {
        BufferedImage image = new BufferedImage(width, height, BufferedImage.TYPE_INT_ARGB);
        ImageComponent2D buffer = new ImageComponent2D(ImageComponent.FORMAT_RGBA, image, false, false);
        buffer.setCapability(ImageComponent2D.ALLOW_IMAGE_READ);
        canvas.setOffScreenBuffer(buffer);
    }

    /** What the last frame of an off-screen canvas from {@link #offScreen} was drawn with; null before one, or on screen. */
    static DrawnFrame lastDrawn(Canvas3D canvas) {
        return canvas instanceof OffScreenCanvas c ? c.drawn : null;
    }

    /**
     * An off-screen canvas whose every frame re-sends the whole GL state. Java 3D 1.7.2 keeps a per-canvas record of
     * the state it last sent (bound textures, shader bin, attributes) and skips what the record says is current. After
     * an on-screen frame it marks that record stale (the Renderer does it after postSwap); after an off-screen frame it
     * does not, while the JOGL pipeline's read-back of the off-screen buffer has meanwhile rebound the frame buffer and
     * textures. So every off-screen frame after the first drew with black textures. {@link #preRender} runs on the
     * renderer thread at the start of each frame, before any geometry: marking the record stale there is what the
     * on-screen path does, with no scene-graph change and so nothing that depends on when Java 3D's update threads
     * run (docs/decisions/render-java3d-offscreen-textures.md).
     */
    private static final class OffScreenCanvas extends Canvas3D {
        private static final java.lang.reflect.Field DIRTY = canvasField("canvasDirty"), TEXTURE_BIN = canvasField("textureBin");

        private volatile DrawnFrame drawn;
        private long frames;

        OffScreenCanvas(GraphicsConfiguration gc) { super(gc, true); }

        @Override public void preRender() {
            try {
                DIRTY.setInt(this, 0xffff);
                TEXTURE_BIN.set(this, null);
            } catch (IllegalAccessException e) {
                throw new IllegalStateException("cannot mark Java 3D's cached canvas state stale: " + e.getMessage(), e);
            }
        }

        /**
         * Records the uniforms the frame was drawn with, on the renderer thread after the frame's geometry, while its GL
         * context is current and Java 3D's program still bound: what GL really used, whichever frame Java 3D's update
         * threads delivered a change in (a scene-graph change from another thread may land a frame late).
         */
        @Override public void postRender() {
            drawn = DrawnFrame.readCurrentProgram(com.jogamp.opengl.GLContext.getCurrentGL().getGL2ES2(), ++frames);
        }

        private static java.lang.reflect.Field canvasField(String name) {
            try {
                java.lang.reflect.Field f = Canvas3D.class.getDeclaredField(name);
                f.setAccessible(true);
                return f;
            } catch (NoSuchFieldException e) {
                throw new IllegalStateException("Java 3D's Canvas3D has no field " + name + " (the off-screen state fix is for 1.7.2)", e);
            }
        }
    }
}
