package org.treps.track;

import org.treps.model.CameraSettings;

/**
 * From an eye point in frame pixels to normalised viewer coordinates: -1..1 across half the frame on either side
 * of the calibrated centre, x towards the right of the screen as the viewer sees it, y upwards.
 */
public final class ViewerMapping {
    private ViewerMapping() {}

    /** The calibrated centre in pixels of a {@code width} x {@code height} frame. */
    public static PixelPoint centre(CameraSettings s, int width, int height) {
        return new PixelPoint(s.centreX() * width, s.centreY() * height);
    }

    /**
     * @param mirrored whether the frame is mirrored; in a camera's own view moving right moves the face left
     */
    public static double viewerX(PixelPoint eye, CameraSettings s, int width, boolean mirrored) {
        double fromCentre = (eye.x() / width - s.centreX()) / 0.5;
        return clamp(mirrored ? fromCentre : -fromCentre);
    }

    public static double viewerY(PixelPoint eye, CameraSettings s, int height) {
        return clamp((s.centreY() - eye.y() / height) / 0.5);
    }

    private static double clamp(double v) { return Math.max(-1, Math.min(1, v)); }
}
