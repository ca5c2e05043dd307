package org.treps.render;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.stream.Collectors;
import org.treps.model.BadInputException;

/**
 * RTIViewer's inspection modes (docs/rendering.md, "Inspection modes"), with their parameters. Every host
 * implements them from the same equations: lit.glsl's {@code MODE_*} defines (chosen by {@link ShaderVariant}), the CPU
 * reference's PixelShader.
 * Immutable; the "with" methods return copies.
 *
 * @param kind              which mode
 * @param seDiffuse         specular enhancement: weight of the grey diffuse term (RTIViewer's "diffuse colour")
 * @param seSpecular        specular enhancement: weight of the highlight (RTIViewer's "specularity")
 * @param seExponent        specular enhancement: the Blinn exponent; large = a narrow lobe that picks out every facet
 * @param gain              diffuse gain: how much steeper n·l falls away from its peak (1 = unchanged)
 * @param rakingElevation   raking: the light's elevation above the canvas, degrees (5..15 is raking)
 * @param rakingAzimuth     raking: where the light comes from, degrees anticlockwise from the canvas right (180 = from the left)
 * @param unsharpGain       unsharp: how much of the normals' high-pass is added back
 * @param unsharpRadius     unsharp: the blur's reach in texels (1..8), the scale of detail that is sharpened
 */
public record RenderMode(Kind kind, double seDiffuse, double seSpecular, double seExponent, double gain,
                         double rakingElevation, double rakingAzimuth, double unsharpGain, int unsharpRadius) {
    /** The grey that specular enhancement paints the canvas in place of its colour. */
    public static final double SE_GREY = 0.75;
    public static final int MAX_UNSHARP_RADIUS = 8;

    public enum Kind {
        DEFAULT("default"), NORMALS("normals"), SPECULAR_ENHANCEMENT("specular-enhancement"),
        DIFFUSE_GAIN("diffuse-gain"), RAKING("raking"), UNSHARP("unsharp");

        private final String cliName;

        Kind(String cliName) { this.cliName = cliName; }

        public String cliName() { return cliName; }

        /** Lit by the default equations: default shading, and raking (the same equations under a preset light). */
        public boolean defaultShading() { return this == DEFAULT || this == RAKING; }

        /** The next mode in menu order, for the viewer's key. */
        public Kind next() { return values()[(ordinal() + 1) % values().length]; }

        @Override public String toString() { return cliName; }

        public static Kind parse(String name) {
            for (Kind k : values()) if (k.cliName.equalsIgnoreCase(name.trim()) || k.name().equalsIgnoreCase(name.trim())) return k;
            throw new BadInputException("--mode '" + name + "': use one of " + names());
        }

        public static String names() { return Arrays.stream(values()).map(Kind::cliName).collect(Collectors.joining(", ")); }
    }

    public static final RenderMode DEFAULT = new RenderMode(Kind.DEFAULT, 0.3, 0.8, 60, 4, 10, 180, 2, 2);

    public RenderMode {
        if (kind == null) throw new IllegalArgumentException("mode kind must not be null");
        if (!(seDiffuse >= 0 && seSpecular >= 0)) throw new IllegalArgumentException("specular enhancement weights must not be negative");
        if (!(seExponent >= 1)) throw new IllegalArgumentException("specular enhancement exponent must be at least 1, was " + seExponent);
        if (!(gain >= 0 && Double.isFinite(gain))) throw new IllegalArgumentException("diffuse gain must be 0 or more, was " + gain);
        if (!(rakingElevation > 0 && rakingElevation < 90)) throw new IllegalArgumentException("raking elevation must lie in 0..90 degrees, was " + rakingElevation);
        if (!Double.isFinite(rakingAzimuth)) throw new IllegalArgumentException("raking azimuth must be finite");
        if (!(unsharpGain >= 0 && Double.isFinite(unsharpGain))) throw new IllegalArgumentException("unsharp gain must be 0 or more, was " + unsharpGain);
        if (unsharpRadius < 1 || unsharpRadius > MAX_UNSHARP_RADIUS)
            throw new IllegalArgumentException("unsharp radius must lie in 1.." + MAX_UNSHARP_RADIUS + " texels, was " + unsharpRadius);
    }

    public RenderMode withKind(Kind k) { return new RenderMode(k, seDiffuse, seSpecular, seExponent, gain, rakingElevation, rakingAzimuth, unsharpGain, unsharpRadius); }

    public RenderMode withSpecularEnhancement(double kd, double ks, double exponent) {
        return new RenderMode(kind, kd, ks, exponent, gain, rakingElevation, rakingAzimuth, unsharpGain, unsharpRadius);
    }

    public RenderMode withGain(double g) { return new RenderMode(kind, seDiffuse, seSpecular, seExponent, g, rakingElevation, rakingAzimuth, unsharpGain, unsharpRadius); }

    public RenderMode withRaking(double elevation, double azimuth) {
        return new RenderMode(kind, seDiffuse, seSpecular, seExponent, gain, elevation, azimuth, unsharpGain, unsharpRadius);
    }

    public RenderMode withUnsharp(double g, int radius) {
        return new RenderMode(kind, seDiffuse, seSpecular, seExponent, gain, rakingElevation, rakingAzimuth, g, radius);
    }

    /** The raking light's direction (x right, y up the canvas, z out), colour of {@code like}. */
    public Light rakingLight(Light like) {
        double e = Math.toRadians(rakingElevation), a = Math.toRadians(rakingAzimuth);
        return new Light(Math.cos(e) * Math.cos(a), Math.cos(e) * Math.sin(a), Math.sin(e), like.red(), like.green(), like.blue(), true);
    }

    /**
     * The lights the equations use: for raking the first light becomes the raking light and the others go dark
     * (the count stays, since a compiled shader's light loop has a fixed length); otherwise {@code lights} as given.
     */
    public List<Light> effectiveLights(List<Light> lights) {
        if (kind != Kind.RAKING) return lights;
        List<Light> out = new ArrayList<>(lights.size());
        out.add(rakingLight(lights.get(0)));
        for (int i = 1; i < lights.size(); i++) out.add(lights.get(i).withColour(0, 0, 0));
        return out;
    }

    /** One line for a status bar or a log: the mode and the parameters it uses. */
    public String describe() {
        return switch (kind) {
            case DEFAULT, NORMALS -> kind.cliName();
            case SPECULAR_ENHANCEMENT -> String.format(Locale.ROOT, "%s (diffuse %.2f, specularity %.2f, exponent %.0f)", kind, seDiffuse, seSpecular, seExponent);
            case DIFFUSE_GAIN -> String.format(Locale.ROOT, "%s (gain %.2f)", kind, gain);
            case RAKING -> String.format(Locale.ROOT, "%s (elevation %.0f°, azimuth %.0f°)", kind, rakingElevation, rakingAzimuth);
            case UNSHARP -> String.format(Locale.ROOT, "%s (gain %.2f, radius %d)", kind, unsharpGain, unsharpRadius);
        };
    }
}
