package org.treps.compose.relief;

import org.treps.model.HeightMap;

/**
 * The horizon of every texel of a height field in {@link #DIRECTIONS} azimuths (Sloan and Cohen's horizon map):
 * how far above the flat the terrain rises when seen from that texel, as the sine of the elevation angle of the
 * highest point in that direction (0 = open to the horizon). A light is hidden from a texel when its own elevation
 * sine is below the horizon's in the light's azimuth, so one bake serves every light position; the mean over the
 * azimuths is the texel's ambient occlusion.
 * <p>
 * Azimuth k points along image direction (cos k·45°, sin k·45°), x right and y <b>down</b> (k = 2 is down the
 * image). The values are stored as bytes {@code round(sqrt(sine) * 255)}: the square root spends the byte's
 * precision on the low horizons a raking light grazes. Two ARGB words per texel carry them, the way the GPU hosts
 * upload them as two RGBA textures: word 0 holds azimuths 0,1,2,3 in R,G,B,A, word 1 azimuths 4,5,6,7.
 */
public final class HorizonMap {
    public static final int DIRECTIONS = 8;
    /** Step of azimuth k in image pixels (x right, y down). */
    static final int[][] STEPS = {{1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}, {1, -1}};
    /** Bit shift of azimuth k % 4 inside its ARGB word: R, G, B, A. */
    static final int[] SHIFTS = {16, 8, 0, 24};

    private final int width, height;
    private final double depth;
    private final int[] low, high;
    private final float[] occlusion;

    /**
     * Wraps baked words without copying (see {@link HorizonBaker#bake}); {@code occlusion} is the unquantised
     * ambient occlusion per texel. Hosts that shrink textures use it to wrap shrunk copies.
     */
    public HorizonMap(int width, int height, double depth, int[] low, int[] high, float[] occlusion) {
        if (low.length != width * height || high.length != width * height || occlusion.length != width * height)
            throw new IllegalArgumentException("horizon arrays must hold " + width * height + " texels");
        if (!(depth >= 0)) throw new IllegalArgumentException("depth must not be negative, was " + depth);
        this.width = width;
        this.height = height;
        this.depth = depth;
        this.low = low;
        this.high = high;
        this.occlusion = occlusion;
    }

    public int width() { return width; }
    public int height() { return height; }

    /** The relief depth it was baked for: how many pixels a height of 1 stands. */
    public double depth() { return depth; }

    /** Azimuths 0..3 as ARGB words (R = 0, G = 1, B = 2, A = 3), rows top first; the caller must not modify it. */
    public int[] lowAzimuths() { return low; }

    /** Azimuths 4..7 as ARGB words (R = 4, G = 5, B = 6, A = 7). */
    public int[] highAzimuths() { return high; }

    /** The stored byte of azimuth {@code k} at ({@code x}, {@code y}). */
    public int stored(int x, int y, int k) {
        int word = (k < 4 ? low : high)[y * width + x];
        return word >>> SHIFTS[k % 4] & 0xff;
    }

    /** The horizon's elevation sine at ({@code x}, {@code y}) in azimuth {@code k}, as the shaders decode it. */
    public double sine(int x, int y, int k) {
        double b = stored(x, y, k) / 255.0;
        return b * b;
    }

    /**
     * Ambient occlusion from the stored horizons: 1 − mean over azimuths of the horizon's elevation sine,
     * so 1 is open ground and 0 a texel walled in on every side. A fresh map the caller owns.
     */
    public HeightMap ambientOcclusion() { return new HeightMap(width, height, occlusion.clone()); }

    static int encode(double sine) { return (int) Math.round(Math.sqrt(Math.max(0, Math.min(1, sine))) * 255); }
}
