package org.treps.painterly;

import java.util.List;
import java.util.Locale;

/**
 * The parameters of Hertzmann's painterly algorithm (SIGGRAPH 1998, section 3), one preset per style.
 * Brush radii are given for a canvas whose longer side is {@link #REFERENCE_SIDE} pixels and scale with
 * the canvas, so a small test image gets proportionally small brushes.
 *
 * @param threshold     error (RGB distance, 0..441) a grid cell must exceed to receive a stroke ("T")
 * @param radii         brush radii from largest to smallest, one layer each ("R1..Rn")
 * @param curvature     curvature filter: 1 follows the gradient normal at once, 0 goes straight ("fc")
 * @param blurFactor    reference blur sigma as a fraction of the radius ("fs")
 * @param gridFactor    grid spacing as a fraction of the radius ("fg")
 * @param minLength     control points a stroke gets before it may stop on a good match
 * @param maxLength     the most control points after the first; 0 makes single dabs
 * @param opacity       stroke opacity multiplying the coverage ("a")
 * @param hueJitter     random hue offset, a fraction of the colour circle, uniform in +-jitter/2 ("jh")
 * @param saturationJitter random saturation offset in +-jitter/2 ("js")
 * @param valueJitter   random value offset in +-jitter/2 ("jv")
 */
public record PainterlyStyle(String name, double threshold, List<Double> radii, double curvature, double blurFactor,
                             double gridFactor, int minLength, int maxLength, double opacity,
                             double hueJitter, double saturationJitter, double valueJitter) {
    /** Longer canvas side at which {@link #radii()} are meant literally. */
    public static final double REFERENCE_SIDE = 1024;

    /** Long curved strokes that follow the image closely; Hertzmann's "impressionist" with an extra large brush. */
    public static final PainterlyStyle IMPRESSIONIST = new PainterlyStyle("impressionist",
            100, List.of(16.0, 8.0, 4.0, 2.0), 1.0, 0.5, 1.0, 4, 16, 1.0, 0, 0, 0);
    /** Long, straighter strokes that keep going, a lower threshold and value jitter. */
    public static final PainterlyStyle EXPRESSIONIST = new PainterlyStyle("expressionist",
            50, List.of(16.0, 8.0, 4.0), 0.25, 0.5, 1.0, 10, 16, 1.0, 0, 0, 0.25);
    /** Small round dabs on a dense grid with strong colour jitter. */
    public static final PainterlyStyle POINTILLIST = new PainterlyStyle("pointillist",
            100, List.of(8.0, 4.0), 1.0, 0.5, 0.5, 0, 0, 1.0, 0.1, 0, 0.3);
    /** Semi-transparent washes with a high threshold. */
    public static final PainterlyStyle COLORIST_WASH = new PainterlyStyle("colorist-wash",
            200, List.of(16.0, 8.0, 4.0), 1.0, 0.5, 1.0, 4, 16, 0.6, 0, 0.15, 0.1);

    public static final List<PainterlyStyle> PRESETS = List.of(IMPRESSIONIST, EXPRESSIONIST, POINTILLIST, COLORIST_WASH);

    public PainterlyStyle {
        radii = List.copyOf(radii);
        if (radii.isEmpty()) throw new IllegalArgumentException("a style needs at least one brush radius");
        for (int i = 0; i < radii.size(); i++) {
            if (!(radii.get(i) > 0)) throw new IllegalArgumentException("brush radius must be positive, was " + radii.get(i));
            if (i > 0 && radii.get(i) > radii.get(i - 1))
                throw new IllegalArgumentException("brush radii must run from large to small, got " + radii);
        }
        if (!(threshold >= 0)) throw new IllegalArgumentException("threshold must be >= 0, was " + threshold);
        if (!(curvature >= 0 && curvature <= 1)) throw new IllegalArgumentException("curvature must lie in 0..1, was " + curvature);
        if (!(blurFactor >= 0)) throw new IllegalArgumentException("blur factor must be >= 0, was " + blurFactor);
        if (!(gridFactor > 0)) throw new IllegalArgumentException("grid factor must be positive, was " + gridFactor);
        if (minLength < 0 || maxLength < 0 || (maxLength > 0 && minLength > maxLength))
            throw new IllegalArgumentException("need 0 <= minLength <= maxLength, was " + minLength + ", " + maxLength);
        if (!(opacity > 0 && opacity <= 1)) throw new IllegalArgumentException("opacity must lie in (0, 1], was " + opacity);
        if (!(hueJitter >= 0 && saturationJitter >= 0 && valueJitter >= 0))
            throw new IllegalArgumentException("colour jitter must be >= 0");
    }

    /** The preset called {@code name} (case-insensitive), or null. */
    public static PainterlyStyle byName(String name) {
        String n = name.toLowerCase(Locale.ROOT);
        for (PainterlyStyle s : PRESETS) if (s.name.equals(n)) return s;
        return null;
    }

    /** Preset names, for help texts and error messages. */
    public static String names() {
        return String.join(", ", PRESETS.stream().map(PainterlyStyle::name).toList());
    }

    boolean hasJitter() {
        return hueJitter > 0 || saturationJitter > 0 || valueJitter > 0;
    }
}
