package org.treps.compose.colour;

/**
 * Colour differences of 8-bit sRGB colours in CIELAB (D65 white): CIE76 (Euclidean) and CIEDE2000 (Sharma, Wu and
 * Dalal, "The CIEDE2000 color-difference formula: implementation notes", Color Research and Application 30(1), 2005).
 * For measuring the Kubelka-Munk canvas against its reference; test code, not part of the product.
 */
public final class DeltaE {
    private static final double XN = 0.95047, YN = 1.0, ZN = 1.08883;

    private DeltaE() {}

    /** L*, a*, b* of 8-bit sRGB colour {@code rgb} (0xRRGGBB). */
    public static double[] lab(int rgb) {
        return lab(Srgb.linear((rgb >>> 16) & 0xFF), Srgb.linear((rgb >>> 8) & 0xFF), Srgb.linear(rgb & 0xFF));
    }

    /** L*, a*, b* of linear sRGB (r, g, b), each clamped to 0..1 as the canvases' images are. */
    public static double[] lab(double r, double g, double b) {
        r = clamp(r);
        g = clamp(g);
        b = clamp(b);
        double x = 0.4124 * r + 0.3576 * g + 0.1805 * b;
        double y = 0.2126 * r + 0.7152 * g + 0.0722 * b;
        double z = 0.0193 * r + 0.1192 * g + 0.9505 * b;
        double fx = f(x / XN), fy = f(y / YN), fz = f(z / ZN);
        return new double[] {116 * fy - 16, 500 * (fx - fy), 200 * (fy - fz)};
    }

    private static double f(double t) {
        return t > 216.0 / 24389 ? Math.cbrt(t) : (24389.0 / 27 * t + 16) / 116;
    }

    public static double cie76(int rgb1, int rgb2) {
        double[] p = lab(rgb1), q = lab(rgb2);
        return Math.sqrt(sq(p[0] - q[0]) + sq(p[1] - q[1]) + sq(p[2] - q[2]));
    }

    public static double ciede2000(int rgb1, int rgb2) {
        return ciede2000(lab(rgb1), lab(rgb2));
    }

    /** CIEDE2000 with k_L = k_C = k_H = 1, step by step as in Sharma et al.'s notes. */
    public static double ciede2000(double[] lab1, double[] lab2) {
        double l1 = lab1[0], a1 = lab1[1], b1 = lab1[2], l2 = lab2[0], a2 = lab2[1], b2 = lab2[2];
        double cBar = (Math.hypot(a1, b1) + Math.hypot(a2, b2)) / 2;
        double c7 = Math.pow(cBar, 7), g = 0.5 * (1 - Math.sqrt(c7 / (c7 + Math.pow(25, 7))));
        double a1p = (1 + g) * a1, a2p = (1 + g) * a2;
        double c1p = Math.hypot(a1p, b1), c2p = Math.hypot(a2p, b2);
        double h1p = hue(a1p, b1), h2p = hue(a2p, b2);
        double dl = l2 - l1, dc = c2p - c1p, dh;
        if (c1p * c2p == 0) dh = 0;
        else if (Math.abs(h2p - h1p) <= 180) dh = h2p - h1p;
        else dh = h2p - h1p > 180 ? h2p - h1p - 360 : h2p - h1p + 360;
        double dH = 2 * Math.sqrt(c1p * c2p) * Math.sin(Math.toRadians(dh / 2));
        double lBar = (l1 + l2) / 2, cBarP = (c1p + c2p) / 2, hBar;
        if (c1p * c2p == 0) hBar = h1p + h2p;
        else if (Math.abs(h1p - h2p) <= 180) hBar = (h1p + h2p) / 2;
        else hBar = h1p + h2p < 360 ? (h1p + h2p + 360) / 2 : (h1p + h2p - 360) / 2;
        double t = 1 - 0.17 * cos(hBar - 30) + 0.24 * cos(2 * hBar) + 0.32 * cos(3 * hBar + 6) - 0.20 * cos(4 * hBar - 63);
        double dTheta = 30 * Math.exp(-sq((hBar - 275) / 25));
        double c7p = Math.pow(cBarP, 7), rc = 2 * Math.sqrt(c7p / (c7p + Math.pow(25, 7)));
        double sl = 1 + 0.015 * sq(lBar - 50) / Math.sqrt(20 + sq(lBar - 50));
        double sc = 1 + 0.045 * cBarP, sh = 1 + 0.015 * cBarP * t;
        double rt = -Math.sin(Math.toRadians(2 * dTheta)) * rc;
        return Math.sqrt(sq(dl / sl) + sq(dc / sc) + sq(dH / sh) + rt * (dc / sc) * (dH / sh));
    }

    private static double hue(double a, double b) {
        if (a == 0 && b == 0) return 0;
        double h = Math.toDegrees(Math.atan2(b, a));
        return h < 0 ? h + 360 : h;
    }

    private static double cos(double degrees) { return Math.cos(Math.toRadians(degrees)); }

    private static double clamp(double v) { return v < 0 ? 0 : Math.min(v, 1); }

    private static double sq(double v) { return v * v; }
}
