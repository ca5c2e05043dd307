package org.treps.compose.colour;

import java.util.Locale;

/** How a stroke's colour combines with the paint beneath it (docs/colour.md). */
public enum ColourMix {
    /** Straight-alpha "over" on sRGB levels, as the painterly renderer and most paint programs do. */
    ALPHA("alpha"),
    /** Kubelka-Munk pigment mixing, the pixel's alpha as the new paint's concentration. */
    KM("km");

    public final String label;

    ColourMix(String label) { this.label = label; }

    /** The mix named {@code name} (alpha or km, any case), or null. */
    public static ColourMix parse(String name) {
        for (ColourMix m : values()) if (m.label.equals(name.toLowerCase(Locale.ROOT))) return m;
        return null;
    }

    /** A canvas of this mix, {@code width x height}, covered with ground colour {@code groundRgb} (0xRRGGBB). */
    public ColourCanvas canvas(int width, int height, int groundRgb) {
        return this == ALPHA ? new AlphaCanvas(width, height, groundRgb) : new KmCanvas(width, height, groundRgb);
    }
}
