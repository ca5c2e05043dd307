package org.treps.model;

import java.util.Comparator;
import java.util.List;

/**
 * The room's light as a canvas hung where the kiosk's camera is would receive it: up to {@link #MAX_LAMPS} dominant
 * lights, strongest first, and an ambient term. The tracker measures it (org.treps.track.roomlight) and the
 * renderers turn it into lights (org.treps.render.RoomLighting); it lives here because those two layers must not
 * know each other. Immutable.
 *
 * <p>Directions are in the screen frame (docs/room-light.md): x to the right as a visitor facing the screen sees it,
 * y up, z out of the screen into the room; the same axes as a directional {@code Light} on the canvas.
 *
 * @param lamps   at most {@link #MAX_LAMPS}, strongest first
 * @param ambientRed the mean linear radiance of the rest of the frame, 0..1 of the camera's full scale (sRGB 255)
 */
public record RoomLight(List<Lamp> lamps, double ambientRed, double ambientGreen, double ambientBlue) {
    /** The renderers' light slots. */
    public static final int MAX_LAMPS = 4;

    /** No lamps, no light. */
    public static final RoomLight DARK = new RoomLight(List.of(), 0, 0, 0);

    public RoomLight {
        lamps = lamps.stream().sorted(Comparator.comparingDouble(Lamp::strength).reversed()).limit(MAX_LAMPS).toList();
        if (!(ambientRed >= 0 && ambientGreen >= 0 && ambientBlue >= 0))
            throw new IllegalArgumentException("ambient must not be negative, was " + ambientRed + "," + ambientGreen + "," + ambientBlue);
    }

    /** Ambient luminance (Rec. 709 weights on linear light). */
    public double ambientLuminance() { return luminance(ambientRed, ambientGreen, ambientBlue); }

    /** Rec. 709 / sRGB luminance of linear RGB. */
    public static double luminance(double r, double g, double b) { return 0.2126 * r + 0.7152 * g + 0.0722 * b; }

    /**
     * One light: the unit vector towards it, its colour and its strength.
     *
     * @param x        towards the lamp: x right, y up, z into the room (normalised here)
     * @param red      linear Rec. 709 colour scaled so that its largest channel is 1 (white: 1, 1, 1)
     * @param strength luminance times solid angle, in the camera's full scale times steradians: what the lamp adds
     *                 to a surface facing it, relative to other lamps and to the ambient (saturated pixels count at
     *                 full scale, so a saturated lamp's strength is a lower bound that grows with its size and halo)
     */
    public record Lamp(double x, double y, double z, double red, double green, double blue, double strength) {
        public Lamp {
            double len = Math.sqrt(x * x + y * y + z * z);
            if (!(len > 1e-12) || !Double.isFinite(len)) throw new IllegalArgumentException("a lamp's direction must be finite and not 0,0,0");
            x /= len;
            y /= len;
            z /= len;
            if (!(red >= 0 && green >= 0 && blue >= 0 && Math.max(red, Math.max(green, blue)) > 0))
                throw new IllegalArgumentException("a lamp's colour must not be negative or black, was " + red + "," + green + "," + blue);
            if (!(strength >= 0 && Double.isFinite(strength))) throw new IllegalArgumentException("a lamp's strength must be finite and not negative, was " + strength);
        }

        /** The angle to {@code o}'s direction, in degrees. */
        public double degreesTo(Lamp o) {
            double dot = x * o.x + y * o.y + z * o.z;
            return Math.toDegrees(Math.acos(Math.max(-1, Math.min(1, dot))));
        }

        public Lamp withStrength(double s) { return new Lamp(x, y, z, red, green, blue, s); }
    }
}
