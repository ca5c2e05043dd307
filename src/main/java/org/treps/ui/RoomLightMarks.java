package org.treps.ui;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Graphics2D;
import java.util.ArrayList;
import java.util.List;
import org.treps.model.CameraPose;
import org.treps.model.CameraSettings;
import org.treps.model.RigCamera;
import org.treps.model.RoomLight;
import org.treps.track.roomlight.RoomLightEstimator;

/**
 * The room light estimate drawn on the calibration dialog's frame (docs/room-light.md): a ring in each lamp's colour
 * where the camera sees it, larger for a stronger lamp, numbered by rank, and the ambient's colour as a swatch in the
 * lower-left corner. Whoever calibrates sees at once whether the lamps sit where the field of view puts them.
 */
final class RoomLightMarks {
    /** One lamp's ring: centre and radius in frame pixels (as shown: mirrored when the frame is), its colour 0xRRGGBB. */
    record Mark(int rank, double x, double y, double radius, int rgb) {}

    private RoomLightMarks() {}

    /**
     * The rings of {@code light} on a {@code width} x {@code height} frame of the camera {@code s} describes, at its
     * whole pose (one camera of a rig: yaw and pitch included, as the dialog measures it); none for a lamp that camera
     * cannot see.
     */
    static List<Mark> of(RoomLight light, CameraSettings s, int width, int height, boolean mirrored) {
        List<Mark> out = new ArrayList<>();
        double strongest = light.lamps().isEmpty() ? 0 : light.lamps().get(0).strength();
        CameraPose pose = RigCamera.of(s).pose();
        for (int i = 0; i < light.lamps().size(); i++) {
            RoomLight.Lamp l = light.lamps().get(i);
            double[] p = RoomLightEstimator.pixelOf(l, s.fovDegrees(), pose, width, height);
            if (p == null) continue;
            double share = strongest > 0 ? l.strength() / strongest : 0;
            double r = (6 + 10 * Math.sqrt(share)) * width / 320.0;
            out.add(new Mark(i + 1, mirrored ? width - p[0] : p[0], p[1], r, srgb(l.red(), l.green(), l.blue())));
        }
        return out;
    }

    /** Linear colour, brightest channel at full scale, as 8-bit sRGB: how the lamp's colour looks on screen. */
    static int srgb(double r, double g, double b) {
        double max = Math.max(r, Math.max(g, b));
        if (!(max > 0)) return 0;
        return channel(r / max) << 16 | channel(g / max) << 8 | channel(b / max);
    }

    private static int channel(double linear) {
        double c = linear <= 0.0031308 ? 12.92 * linear : 1.055 * Math.pow(linear, 1 / 2.4) - 0.055;
        return (int) Math.round(Math.max(0, Math.min(1, c)) * 255);
    }

    static void draw(Graphics2D g, List<Mark> marks, RoomLight light, double scale, int height) {
        for (Mark m : marks) {
            int x = (int) Math.round(m.x() - m.radius()), y = (int) Math.round(m.y() - m.radius()), d = (int) Math.round(2 * m.radius());
            // a dark ring under the coloured one, so a white lamp's ring shows on a white wall too
            g.setStroke(new BasicStroke((float) (4 / scale)));
            g.setColor(Color.BLACK);
            g.drawOval(x, y, d, d);
            g.setStroke(new BasicStroke((float) (2 / scale)));
            g.setColor(new Color(m.rgb()));
            g.drawOval(x, y, d, d);
            g.drawString(Integer.toString(m.rank()), (float) (m.x() + m.radius() + 2), (float) (m.y() - m.radius()));
        }
        if (light == null) return;
        int side = 14;
        g.setColor(new Color(srgb(light.ambientRed(), light.ambientGreen(), light.ambientBlue())));
        g.fillRect(2, height - side - 2, side, side);
        g.setColor(Color.BLACK);
        g.setStroke(new BasicStroke((float) (1 / scale)));
        g.drawRect(2, height - side - 2, side, side);
    }
}
