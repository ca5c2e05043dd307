package org.treps.render.viewer;

import org.jogamp.java3d.Canvas3D;
import org.treps.model.NormalMap;
import org.treps.model.RgbaImage;
import org.treps.render.Lighting;
import org.treps.render.Relief;
import org.treps.render.ReliefMaps;
import org.treps.render.Shading;

/** Builds the Java 3D viewer of a shading model on a canvas. */
public final class Viewers {
    private Viewers() {}

    /**
     * Longest texture side the viewer uploads. Java 3D reports the real limit only once a canvas is on screen;
     * 16384 is llvmpipe's and most desktop GPUs' limit, so larger canvases are shrunk up front.
     */
    public static final int MAX_TEXTURE_SIDE = 16384;

    /** A live viewer of {@code colour} and {@code normals} (same size, not modified) on {@code canvas}. */
    public static CanvasViewer create(Shading shading, Canvas3D canvas, RgbaImage colour, NormalMap normals, Lighting lighting) {
        return create(shading, canvas, colour, normals, lighting, notice -> {});
    }

    /** As above; textures longer than {@link #MAX_TEXTURE_SIDE} are shrunk by a whole factor and {@code notices} hears of it. */
    public static CanvasViewer create(Shading shading, Canvas3D canvas, RgbaImage colour, NormalMap normals, Lighting lighting,
                                      java.util.function.Consumer<String> notices) {
        return create(shading, canvas, colour, normals, null, Relief.NONE, lighting, notices);
    }

    /**
     * As above with a height field: {@code relief} (may be null, same size) gives the viewer shadows, occlusion and,
     * under off-axis head coupling, parallax; {@code initial} says which of them start switched on.
     */
    public static CanvasViewer create(Shading shading, Canvas3D canvas, RgbaImage colour, NormalMap normals, ReliefMaps relief,
                                      Relief initial, Lighting lighting, java.util.function.Consumer<String> notices) {
        int f = org.treps.render.TextureFit.factor(colour.width(), colour.height(), MAX_TEXTURE_SIDE);
        if (f > 1) {
            notices.accept("the canvas (" + colour.width() + "x" + colour.height() + ") exceeds the " + MAX_TEXTURE_SIDE
                    + "-pixel texture limit; shown shrunk by " + f);
            colour = org.treps.render.TextureFit.shrink(colour, f);
            normals = org.treps.render.TextureFit.shrink(normals, f);
            if (relief != null) relief = relief.shrink(f);
        }
        CanvasViewer viewer = shading == Shading.GOURAUD
                ? new GouraudViewer(canvas, colour, normals, lighting)
                : new ShaderViewer(canvas, colour, normals, relief, initial, lighting, shading);
        viewer.start();
        return viewer;
    }
}
