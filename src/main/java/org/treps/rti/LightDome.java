package org.treps.rti;

import java.util.ArrayList;
import java.util.List;
import org.treps.render.Light;

/**
 * Light directions for an RTI capture, like a dome of lamps over the canvas: spread evenly over the
 * hemisphere above {@link #MIN_ELEVATION_DEGREES}. Real domes stop short of the horizon too: a polynomial or
 * a low-order harmonic cannot follow n·l down to grazing light, and the fit over the whole dome would suffer.
 */
public final class LightDome {
    /** The lowest lamp's elevation above the canvas. */
    public static final double MIN_ELEVATION_DEGREES = 15;
    /** The fewest lights the six PTM coefficients can be fitted from with some redundancy. */
    public static final int MIN_LIGHTS = 6;
    public static final int DEFAULT_LIGHTS = 48;

    private LightDome() {}

    /**
     * {@code n} white directional lights on a Fibonacci spiral over the cap above the minimum elevation, equal
     * solid angle apiece. Deterministic.
     */
    public static List<Light> lights(int n) {
        if (n < MIN_LIGHTS) throw new IllegalArgumentException("need at least " + MIN_LIGHTS + " lights, got " + n);
        return spiral(n, 0);
    }

    /**
     * Directions for checking a fit that none of {@link #lights(int)}'s would be: the same spiral turned by
     * half a step, at mid elevations (25° to 70°), where an inspector mostly looks and the fit is meant to be good.
     */
    public static List<Light> heldOut(int n) {
        List<Light> out = new ArrayList<>();
        for (int i = 0; i < n; i++) {
            double elevation = Math.toRadians(25 + 45.0 * i / Math.max(1, n - 1));
            double azimuth = GOLDEN_ANGLE * (i + 0.5) + 0.3;
            out.add(fromAngles(elevation, azimuth));
        }
        return out;
    }

    /** A white directional light at {@code elevation} above the canvas, {@code azimuth} anticlockwise from the canvas right. */
    public static Light fromAngles(double elevation, double azimuth) {
        double r = Math.cos(elevation);
        return Light.towards(r * Math.cos(azimuth), r * Math.sin(azimuth), Math.sin(elevation));
    }

    private static final double GOLDEN_ANGLE = Math.PI * (3 - Math.sqrt(5));

    private static List<Light> spiral(int n, double turn) {
        double zMin = Math.sin(Math.toRadians(MIN_ELEVATION_DEGREES));
        List<Light> out = new ArrayList<>(n);
        for (int i = 0; i < n; i++) {
            // equal steps in z are equal areas on a sphere (Archimedes), so the lamps spread evenly
            double z = 1 - (1 - zMin) * (i + 0.5) / n;
            double r = Math.sqrt(1 - z * z);
            double a = GOLDEN_ANGLE * i + turn;
            out.add(Light.towards(r * Math.cos(a), r * Math.sin(a), z));
        }
        return out;
    }
}
