package org.treps.render;

/**
 * How the height field takes part in a frame (docs/rendering.md, "Relief"): cast shadows from every light, ambient
 * occlusion, and parallax for an eye at a given point. Immutable; the "with" methods return copies. The relief's
 * depth is not here: it belongs to the baked {@link ReliefMaps}, because the horizons are computed for it.
 *
 * @param shadows   cast soft self-shadows from every light
 * @param lightSize the lights' diameter in canvas widths (≥ 0): a wider light, a wider penumbra
 * @param occlusion darken the ambient term by the horizon-based ambient occlusion
 * @param eye       the eye for parallax through the canvas window, in canvas units like a light (x, y 0..1 from the
 *                  top-left, y down; z in canvas widths); null keeps today's head-on view
 */
public record Relief(boolean shadows, double lightSize, boolean occlusion, Eye eye) {
    /** The light size when none is given: 2 % of the canvas width, a small lamp. */
    public static final double DEFAULT_LIGHT_SIZE = 0.02;
    /** Nothing from the height field: the flat, normal-mapped quad. */
    public static final Relief NONE = new Relief(false, DEFAULT_LIGHT_SIZE, false, null);
    /** What the renderers do with a height map unless told otherwise: shadows and occlusion, head-on. */
    public static final Relief DEFAULT = new Relief(true, DEFAULT_LIGHT_SIZE, true, null);

    /** An eye point in canvas units (see {@link Relief}). */
    public record Eye(double x, double y, double z) {
        public Eye {
            if (!(Double.isFinite(x) && Double.isFinite(y))) throw new IllegalArgumentException("the eye's x,y must be finite");
            if (!(z > 0 && Double.isFinite(z))) throw new IllegalArgumentException("the eye must be in front of the canvas (z > 0), was " + z);
        }
    }

    public Relief {
        if (!(lightSize >= 0 && Double.isFinite(lightSize))) throw new IllegalArgumentException("light size must be 0 or more, was " + lightSize);
    }

    public Relief withShadows(boolean on) { return new Relief(on, lightSize, occlusion, eye); }

    public Relief withLightSize(double size) { return new Relief(shadows, size, occlusion, eye); }

    public Relief withOcclusion(boolean on) { return new Relief(shadows, lightSize, on, eye); }

    public Relief withEye(Eye e) { return new Relief(shadows, lightSize, occlusion, e); }

    /** Whether any of it needs the height map. */
    public boolean usesHeight() { return shadows || occlusion || eye != null; }
}
