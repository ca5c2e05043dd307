package org.treps.render.viewer;

import org.jogamp.java3d.Canvas3D;
import org.treps.model.NormalMap;
import org.treps.model.RgbaImage;
import org.treps.render.Lighting;
import org.treps.render.Shading;

/** Builds the Java 3D viewer of a shading model on a canvas. */
public final class Viewers {
    private Viewers() {}

    /** A live viewer of {@code colour} and {@code normals} (same size, not modified) on {@code canvas}. */
    public static CanvasViewer create(Shading shading, Canvas3D canvas, RgbaImage colour, NormalMap normals, Lighting lighting) {
        CanvasViewer viewer = shading == Shading.GOURAUD
                ? new GouraudViewer(canvas, colour, normals, lighting)
                : new ShaderViewer(canvas, colour, normals, lighting, shading);
        viewer.start();
        return viewer;
    }
}
