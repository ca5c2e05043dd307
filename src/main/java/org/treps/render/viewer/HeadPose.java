package org.treps.render.viewer;

import org.jogamp.java3d.Transform3D;
import org.jogamp.java3d.TransformGroup;
import org.jogamp.java3d.View;
import org.treps.render.Lighting;
import org.treps.render.Relief;

/**
 * Where a viewer offset puts the view and the shading's viewer: off-axis, a true window (the eye moves, the canvas
 * stays; {@link WindowProjection}); otherwise the seed's tilt of the canvas by the coupling's angle.
 */
final class HeadPose {
    private HeadPose() {}

    /**
     * Sets {@code view}'s projection and {@code tilt}'s transform for {@code o}; returns the tracked eye on the canvas
     * (what the parallax uses) off-axis, else null.
     *
     * @param windowAspect   the shown window's height over width
     * @param paintingAspect the canvas quad's height over width
     */
    static Relief.Eye apply(ViewerOffset o, HeadCoupling how, View view, TransformGroup tilt, double windowAspect, double paintingAspect) {
        double nominal = CanvasViewer.HALF_WIDTH / Math.tan(view.getFieldOfView() / 2);
        // a tracker that knows the eye's distance (a true window) moves the eye in depth too
        double eyeDistance = Double.isNaN(o.z()) ? nominal : o.z() * 2 * CanvasViewer.HALF_WIDTH;
        if (how.offAxis()) {
            tilt.setTransform(new Transform3D());
            WindowProjection.apply(view, o, windowAspect, eyeDistance, nominal);
            return WindowProjection.eyeOnCanvas(o, windowAspect, paintingAspect, eyeDistance);
        }
        view.setCompatibilityModeEnable(false);
        double max = Math.toRadians(how.maxAngleDegrees());
        Transform3D ry = new Transform3D(), rx = new Transform3D();
        ry.rotY(-o.x() * max);   // viewer to the right: the canvas turns its face to the left of the line of sight
        rx.rotX(-o.y() * max);   // viewer lower: the canvas faces upward
        ry.mul(rx);
        tilt.setTransform(ry);
        return null;
    }

    /**
     * The shading's viewer follows the head: the eye's position relative to the (possibly tilted) canvas. Off-axis it
     * is the tracked eye itself, the one the parallax and the window's frustum use, so that the highlights are seen
     * from where the relief is (the CPU reference and OSMesa take the parallax eye as the viewer too).
     */
    static Lighting lighting(Lighting l, ViewerOffset o, HeadCoupling coupling, Relief.Eye eye, double paintingAspect) {
        if (coupling.offAxis() && eye != null) return l.withViewer(eye.x(), eye.y(), eye.z());
        if (o.equals(ViewerOffset.CENTRE)) return l;
        double z = l.viewerZ();
        double max = Math.toRadians(coupling.maxAngleDegrees());
        double dx = coupling.offAxis() ? o.x() * 0.5 : z * Math.tan(o.x() * max);
        double dy = coupling.offAxis() ? o.y() * 0.5 : z * Math.tan(o.y() * max) / paintingAspect;
        return l.withViewer(0.5 + dx, 0.5 + dy, z);
    }
}
