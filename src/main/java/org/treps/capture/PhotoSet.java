package org.treps.capture;

/**
 * The photos of a capture, all one size, read one at a time: the fit streams over them pass by pass, so a set
 * never has to be held in memory at once (48 photos of 4096² are 9.7 GB as float RGB). Implementations may
 * decode a photo anew on every call or keep the set cached when it fits.
 */
public interface PhotoSet {
    int count();
    int width();
    int height();

    /**
     * Whether every photo is in memory, so the fit may read any photo's row at any time (it then fits row by row,
     * all passes at once) rather than streaming one photo at a time through each pass.
     */
    default boolean held() { return false; }

    /** Photo {@code k}, ready for its rows to be read from several threads at once. */
    Photo photo(int k);

    /** One decoded photo. */
    interface Photo {
        /**
         * Fills {@code rgb} (at least 3 x width) with row {@code y} in linear light, 0..1 (1 is the sensor's white);
         * a sample at or above {@link PhotometricFit#SATURATED} is taken as clipped.
         */
        void row(int y, float[] rgb);

        /** Row {@code y} as {@link #row} gives it, each channel in its own array (at least width long). */
        default void row(int y, float[] red, float[] green, float[] blue) {
            float[] rgb = new float[3 * red.length];
            row(y, rgb);
            for (int x = 0; x < red.length; x++) { red[x] = rgb[3 * x]; green[x] = rgb[3 * x + 1]; blue[x] = rgb[3 * x + 2]; }
        }
    }
}
