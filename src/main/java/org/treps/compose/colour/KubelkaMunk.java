package org.treps.compose.colour;

/**
 * Kubelka-Munk theory for an opaque paint layer (Kubelka and Munk 1931): at each wavelength a paint of
 * absorption K and scattering S reflects {@code R = 1 + K/S - sqrt((K/S)^2 + 2 K/S)}, and, conversely,
 * {@code K/S = (1 - R)^2 / (2R)}. Pigments mix by Duncan's rule (1940): {@code K = sum c_i K_i},
 * {@code S = sum c_i S_i} over their concentrations c_i.
 *
 * <p>A colour alone gives only K/S, not K and S apart. Each paint here is given a scattering power
 * independent of wavelength and proportional to its luminance (with a floor): light paints are light
 * because they scatter (white pigments are the strong scatterers), dark ones absorb and scatter little.
 * That is what makes a dark blue a weaker tinter than the yellow it is mixed into, as real cobalt blue is;
 * with equal scattering (the single-constant model) the blue swamps the yellow and the mix turns teal.
 * docs/colour.md discusses the choice.
 */
public final class KubelkaMunk {
    /** Scattering of the darkest paints, relative to white's 1. */
    static final double MIN_SCATTERING = 0.02;

    private KubelkaMunk() {}

    public static double ks(double reflectance) {
        double r = reflectance;
        return (1 - r) * (1 - r) / (2 * r);
    }

    public static double reflectance(double ks) {
        return 1 + ks - Math.sqrt(ks * ks + 2 * ks);
    }

    /** One paint: its K/S spectrum (Spectra.BANDS values) and its scattering power. */
    public record Paint(float[] ks, float scattering) {}

    /** The paint whose masstone is linear sRGB colour (r, g, b). */
    public static Paint paint(double r, double g, double b) {
        double[] refl = ReflectanceFit.spectrum(r, g, b);
        float[] ks = new float[refl.length];
        for (int i = 0; i < refl.length; i++) ks[i] = (float) ks(refl[i]);
        double luminance = 0.2126 * r + 0.7152 * g + 0.0722 * b;
        return new Paint(ks, (float) Math.max(MIN_SCATTERING, Math.min(1, luminance)));
    }

    /**
     * The weight of new paint of scattering {@code sNew} at concentration {@code c} over old paint of
     * scattering {@code sOld} in the mixture's K/S: Duncan's rule with K = (K/S) S divides out to this.
     */
    public static float weight(float c, float sNew, float sOld) {
        float n = c * sNew;
        return n / (n + (1 - c) * sOld);
    }

    /** Linear sRGB of a K/S spectrum stored at {@code ks[offset..offset+BANDS)}. */
    public static void rgb(float[] ks, int offset, double[] scratch, double[] out) {
        for (int i = 0; i < Spectra.BANDS; i++) scratch[i] = reflectance(ks[offset + i]);
        Spectra.rgb(scratch, out);
    }
}
