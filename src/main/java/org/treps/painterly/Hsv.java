package org.treps.painterly;

/** HSV conversions for colour jitter; hue in turns (0..1), saturation and value in 0..1. */
final class Hsv {
    private Hsv() {}

    static float[] fromRgb(int r, int g, int b) {
        float rf = r / 255f, gf = g / 255f, bf = b / 255f;
        float max = Math.max(rf, Math.max(gf, bf)), min = Math.min(rf, Math.min(gf, bf));
        float d = max - min;
        float h;
        if (d == 0) h = 0;
        else if (max == rf) h = ((gf - bf) / d) / 6f;
        else if (max == gf) h = ((bf - rf) / d + 2) / 6f;
        else h = ((rf - gf) / d + 4) / 6f;
        if (h < 0) h += 1;
        return new float[] {h, max == 0 ? 0 : d / max, max};
    }

    /** 0xRRGGBB; hue wraps, saturation and value are clamped to 0..1. */
    static int toRgb(float h, float s, float v) {
        h = h - (float) Math.floor(h);
        s = Math.max(0, Math.min(1, s));
        v = Math.max(0, Math.min(1, v));
        float h6 = h * 6;
        int sector = Math.min(5, (int) h6);
        float f = h6 - sector;
        float p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
        float r, g, b;
        switch (sector) {
            case 0 -> { r = v; g = t; b = p; }
            case 1 -> { r = q; g = v; b = p; }
            case 2 -> { r = p; g = v; b = t; }
            case 3 -> { r = p; g = q; b = v; }
            case 4 -> { r = t; g = p; b = v; }
            default -> { r = v; g = p; b = q; }
        }
        return ColourPlanes.level(r * 255) << 16 | ColourPlanes.level(g * 255) << 8 | ColourPlanes.level(b * 255);
    }
}
