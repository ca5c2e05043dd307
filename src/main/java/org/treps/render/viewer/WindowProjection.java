package org.treps.render.viewer;

import org.jogamp.java3d.Transform3D;
import org.jogamp.java3d.View;
import org.jogamp.vecmath.Vector3d;
import org.treps.render.OffAxisFrustum;
import org.treps.render.Relief;

/**
 * The true-window view of a {@link CanvasViewer}: the eye at a head-tracked offset, looking through the edges of the
 * Java 3D canvas (the quad spans x -1..1, so the window is {@code 2 * HALF_WIDTH} wide). {@link OffAxisFrustum}
 * holds the math in window widths; this turns it into Java 3D's projection and the relief's eye.
 */
final class WindowProjection {
    private static final double WINDOW_WIDTH = 2 * CanvasViewer.HALF_WIDTH;

    private WindowProjection() {}

    /**
     * Sets {@code view}'s projection for an eye at offset {@code o} and distance {@code d}; {@code windowAspect} is the
     * canvas's height over width, and the view platform sits on the axis at {@code platform}, from where the eye moves.
     */
    static void apply(View view, ViewerOffset o, double windowAspect, double d, double platform) {
        OffAxisFrustum f = OffAxisFrustum.through(windowAspect, (o.x() + 1) / 2, (o.y() + 1) / 2 * windowAspect, d / WINDOW_WIDTH,
                view.getFrontClipDistance() / WINDOW_WIDTH, view.getBackClipDistance() / WINDOW_WIDTH).scaled(WINDOW_WIDTH);
        Transform3D frustum = new Transform3D();
        frustum.frustum(f.left(), f.right(), f.bottom(), f.top(), f.near(), f.far());
        Transform3D vpcToEc = new Transform3D();
        vpcToEc.setTranslation(new Vector3d(-f.eyeX(), -f.eyeY(), -(d - platform)));
        view.setCompatibilityModeEnable(true);
        view.setLeftProjection(frustum);
        view.setVpcToEc(vpcToEc);
    }

    /**
     * The same eye in canvas units (x, y 0..1 of the canvas from its top-left, z in canvas widths): the quad is as wide
     * as the window, and its height differs from the window's by the two aspects.
     */
    static Relief.Eye eyeOnCanvas(ViewerOffset o, double windowAspect, double canvasAspect, double d) {
        return new Relief.Eye(0.5 + o.x() / 2, 0.5 + o.y() / 2 * windowAspect / canvasAspect, d / WINDOW_WIDTH);
    }
}
