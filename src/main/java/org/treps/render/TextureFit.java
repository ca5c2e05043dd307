package org.treps.render;

import org.treps.model.NormalMap;
import org.treps.model.RgbaImage;

/**
 * Shrinks textures that exceed the GL's largest texture side by a whole factor (box filter), so a
 * huge painting still renders, a little softer, instead of failing.
 */
public final class TextureFit {
    private TextureFit() {}

    /** The whole factor by which {@code width x height} must shrink to fit {@code maxSide}; 1 when it fits. */
    public static int factor(int width, int height, int maxSide) {
        int longest = Math.max(width, height);
        return longest <= maxSide ? 1 : (longest + maxSide - 1) / maxSide;
    }

    /** {@code image} (not modified) averaged over {@code f x f} blocks; partial blocks at the edges average what they hold. */
    public static RgbaImage shrink(RgbaImage image, int f) {
        if (f == 1) return image;
        int w = (image.width() + f - 1) / f, h = (image.height() + f - 1) / f;
        int[] out = new int[w * h];
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++) {
                long a = 0, r = 0, g = 0, b = 0, n = 0;
                for (int yy = y * f; yy < Math.min(image.height(), y * f + f); yy++)
                    for (int xx = x * f; xx < Math.min(image.width(), x * f + f); xx++) {
                        int p = image.argb(xx, yy);
                        a += p >>> 24; r += p >> 16 & 0xff; g += p >> 8 & 0xff; b += p & 0xff; n++;
                    }
                out[y * w + x] = (int) ((a + n / 2) / n) << 24 | (int) ((r + n / 2) / n) << 16 | (int) ((g + n / 2) / n) << 8 | (int) ((b + n / 2) / n);
            }
        return new RgbaImage(w, h, out);
    }

    /** {@code normals} (not modified) averaged over {@code f x f} blocks and renormalised. */
    public static NormalMap shrink(NormalMap normals, int f) {
        if (f == 1) return normals;
        int w = (normals.width() + f - 1) / f, h = (normals.height() + f - 1) / f;
        float[] out = new float[3 * w * h];
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++) {
                double sx = 0, sy = 0, sz = 0;
                for (int yy = y * f; yy < Math.min(normals.height(), y * f + f); yy++)
                    for (int xx = x * f; xx < Math.min(normals.width(), x * f + f); xx++) {
                        sx += normals.x(xx, yy); sy += normals.y(xx, yy); sz += normals.z(xx, yy);
                    }
                double len = Math.sqrt(sx * sx + sy * sy + sz * sz);
                int i = 3 * (y * w + x);
                if (len == 0) { out[i + 2] = 1; continue; }
                out[i] = (float) (sx / len); out[i + 1] = (float) (sy / len); out[i + 2] = (float) (sz / len);
            }
        return new NormalMap(w, h, out);
    }

    /** {@code heights} (not modified) averaged over {@code f x f} blocks. */
    public static org.treps.model.HeightMap shrink(org.treps.model.HeightMap heights, int f) {
        if (f == 1) return heights;
        int w = (heights.width() + f - 1) / f, h = (heights.height() + f - 1) / f;
        float[] out = new float[w * h];
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++) {
                double sum = 0;
                int n = 0;
                for (int yy = y * f; yy < Math.min(heights.height(), y * f + f); yy++)
                    for (int xx = x * f; xx < Math.min(heights.width(), x * f + f); xx++) { sum += heights.get(xx, yy); n++; }
                out[y * w + x] = (float) (sum / n);
            }
        return new org.treps.model.HeightMap(w, h, out);
    }
}
