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

    private Canvases() {}

    /** A canvas to put in a window. */
    public static Canvas3D onScreen() {
        return new Canvas3D(SimpleUniverse.getPreferredConfiguration());
    }

    /**
     * A canvas that renders into a {@code width x height} image. Its screen is given the size and pitch of a real
     * display: Java 3D scales clip distances by the physical screen width, so a screen the size of a small image
     * would clip the whole scene away.
     */
    public static Canvas3D offScreen(int width, int height) {
        GraphicsConfiguration gc = SimpleUniverse.getPreferredConfiguration();
        Canvas3D canvas = new Canvas3D(gc, true);
        Screen3D screen = canvas.getScreen3D();
        java.awt.Rectangle bounds = gc.getBounds();
        int sw = Math.max(bounds.width, width), sh = Math.max(bounds.height, height);
        screen.setSize(sw, sh);
        screen.setPhysicalScreenWidth(METRES_PER_PIXEL * sw);
        screen.setPhysicalScreenHeight(METRES_PER_PIXEL * sh);
        BufferedImage image = new BufferedImage(width, height, BufferedImage.TYPE_INT_ARGB);
        ImageComponent2D buffer = new ImageComponent2D(ImageComponent.FORMAT_RGBA, image, false, false);
        buffer.setCapability(ImageComponent2D.ALLOW_IMAGE_READ);
        canvas.setOffScreenBuffer(buffer);
        return canvas;
    }
}
