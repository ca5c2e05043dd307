package org.treps.compose.colour;

/**
 * A 16-bit unsigned float for the Kubelka-Munk canvas: 5 exponent bits and 11 mantissa bits (IEEE half has 10 and
 * a sign, which K/S and scattering never need), scaled to hold 2^-17 .. 16,380 as normal numbers and smaller values
 * with gradual underflow in steps of 2^-28. The 8-bit colours' K/S lie in 5e-9 .. 6,910 (white to saturated primaries;
 * every third level of each channel tried), scattering in 0.02 .. 1. Rounding is to nearest (or dithered, below), a
 * relative error of at most 2^-12 (2.4e-4) on normal numbers; docs/colour.md gives what that does to the colours.
 *
 * <p>The code is the top 16 of the 28 low bits of the float {@code v * 2^-109}: the scale puts 16,380 at the
 * float's 31st biased exponent, so the float's own exponent, mantissa and subnormals do the work.
 */
final class UnsignedHalf {
    private static final float DOWN = 0x1p-109f, UP = 0x1p109f;
    /** Half of the 12 dropped bits: round to nearest, ties up (the carry into the exponent is right too). */
    private static final int HALF = 0x800;
    static final int MAX_CODE = 0xFFFF;
    /** The largest value a code holds; larger ones are stored as this. */
    static final float MAX = decode((short) MAX_CODE);

    private UnsignedHalf() {}

    /** The nearest code to {@code v}: {@link #MAX}'s above it, 0's for 0, below 0 or NaN (which K/S never is). */
    static short encode(float v) {
        // negative zero's sign bit would otherwise read as a huge code
        if (!(v > 0)) return 0;
        int c = (Float.floatToRawIntBits(v * DOWN) + HALF) >>> 12;
        return (short) (c > MAX_CODE ? MAX_CODE : c);
    }

    /**
     * {@code v}'s code rounded up with the probability of its fraction: {@code dither} (0 .. 4095, uniformly
     * random) is added to the 12 bits that are dropped. On average this is {@code v} itself, so a long run of small
     * steps (faint paint over similar paint) adds up; rounded to nearest, each step under half a code would be lost.
     */
    static short encode(float v, int dither) {
        if (!(v > 0)) return 0;
        int c = (Float.floatToRawIntBits(v * DOWN) + dither) >>> 12;
        return (short) (c > MAX_CODE ? MAX_CODE : c);
    }

    static float decode(short code) {
        return Float.intBitsToFloat((code & 0xFFFF) << 12) * UP;
    }
}
