package org.treps.render.viewer;

import java.util.function.DoubleFunction;
import org.treps.render.Light;

/** A slow automatic path for the light, so a gallery screen with no camera never stands still. */
public final class LightSweep {
    private LightSweep() {}

    /**
     * The light circles an ellipse over the canvas (x 0.1..0.9, y 0.2..0.8) once every {@code periodSeconds},
     * keeping {@code light}'s height and colour.
     */
    public static DoubleFunction<Light> ellipse(Light light, double periodSeconds) {
        if (!(periodSeconds > 0)) throw new IllegalArgumentException("the period must be positive, was " + periodSeconds);
        return t -> {
            double a = 2 * Math.PI * t / periodSeconds;
            return light.at(0.5 + 0.4 * Math.cos(a), 0.5 + 0.3 * Math.sin(a), light.z());
        };
    }
}
