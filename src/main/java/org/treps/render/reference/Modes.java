package org.treps.render.reference;

import org.treps.render.RenderMode;

/** The parts of lit.glsl's modes.glsl that work on the normal texture, in double precision. */
final class Modes {
    private Modes() {}

    /**
     * The encoded normal (0..1 per channel, as the texture holds it) of the texel at {@code at}, after the mode's
     * unsharp masking: itself plus gain times its difference from a 3x3 tent blur of taps {@code radius} texels apart,
     * edges clamped (GL_CLAMP_TO_EDGE).
     */
    static double[] encodedNormal(RenderMode mode, byte[] texture, int at, int w, int h) {
        double[] e = {unit(texture[at]), unit(texture[at + 1]), unit(texture[at + 2])};
        if (mode.kind() != RenderMode.Kind.UNSHARP) return e;
        int texel = at / 3, tx = texel % w, ty = texel / w, r = mode.unsharpRadius();
        double[] blur = new double[3];
        for (int j = -1; j <= 1; j++)
            for (int i = -1; i <= 1; i++) {
                double weight = (i == 0 ? 2 : 1) * (j == 0 ? 2 : 1);
                int x = Math.max(0, Math.min(w - 1, tx + i * r)), y = Math.max(0, Math.min(h - 1, ty + j * r));
                int o = 3 * (y * w + x);
                for (int c = 0; c < 3; c++) blur[c] += weight * unit(texture[o + c]);
            }
        for (int c = 0; c < 3; c++) e[c] += mode.unsharpGain() * (e[c] - blur[c] / 16);
        return e;
    }

    private static final int[] BINOMIAL = {1, 4, 6, 4, 1};

    /** lit.glsl's varnishNormal: the encoded normal of a 5x5 binomial blur of taps {@code r} texels apart, edges clamped. */
    static double[] varnishTexel(byte[] texture, int at, int w, int h, int r) {
        int texel = at / 3, tx = texel % w, ty = texel / w;
        double[] blur = new double[3];
        for (int j = -2; j <= 2; j++)
            for (int i = -2; i <= 2; i++) {
                double weight = BINOMIAL[i + 2] * BINOMIAL[j + 2];
                int x = Math.max(0, Math.min(w - 1, tx + i * r)), y = Math.max(0, Math.min(h - 1, ty + j * r));
                int o = 3 * (y * w + x);
                for (int c = 0; c < 3; c++) blur[c] += weight * unit(texture[o + c]);
            }
        for (int c = 0; c < 3; c++) blur[c] /= 256;
        return blur;
    }

    private static double unit(byte b) { return (b & 0xff) / 255.0; }
}
