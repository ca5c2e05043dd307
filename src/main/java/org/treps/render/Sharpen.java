package org.treps.render;

import java.awt.image.BufferedImage;
import java.awt.image.DataBufferInt;
import java.util.stream.IntStream;

/**
 * A 5-tap sharpen of an RGB image: each channel becomes {@code (1 + 4a) c - a (left + right + up + down)} with a = 1/8,
 * edges clamped, results rounded and clamped to 0..255. A reduced frame stretched bilinearly to the screen is softer than
 * a full-size one twice over (it is drawn with fewer samples, and linear interpolation smooths again); sharpening it
 * before the stretch gives back part of that contrast, as a contrast-restoring sharpen does after an upscale in
 * real-time renderers, while the stretch stays the display's cheap bilinear one. The two together make a cubic-like
 * reconstruction kernel (the tent convolved with the taps, negative lobes of depth a) at the cost of one pass over the
 * small frame's pixels, not the screen's.
 * <p>
 * Why 1/8: on the kiosk's frames at 0.6, 0.7 and 0.8 of 1920x1080 the SSIM of the stretched frame against a full-size
 * one is flat for a in 0.10..0.125 and falls either side (at 0.7: 0.9511 unsharpened, 0.9593 at 0.075, 0.9600 at 0.125,
 * 0.9592 at 0.15); 1/8 makes it exact integer arithmetic. A Catmull-Rom stretch scores 0.9612 there but costs a
 * 16-tap sum for each of the screen's pixels (docs/performance.md, "Dynamic render scale").
 */
public final class Sharpen {
    private static final int BAND = 64;   // rows a task

    private Sharpen() {}

    /**
     * {@code src} sharpened into {@code into}; both TYPE_INT_RGB or TYPE_INT_ARGB images of one size, whole (not
     * subimages), {@code src} read and not modified (alpha ignored), {@code into} written opaque. Returns {@code into}.
     * Rows go out in bands over the cores; the result does not depend on how many there are.
     */
    public static BufferedImage of(BufferedImage src, BufferedImage into) {
        int w = src.getWidth(), h = src.getHeight();
        if (into.getWidth() != w || into.getHeight() != h)
            throw new IllegalArgumentException("sharpen writes an image of the source's size " + w + "x" + h + ", got " + into.getWidth() + "x" + into.getHeight());
        if (src == into) throw new IllegalArgumentException("sharpen cannot write into the image it reads");
        int[] in = ints(src), out = ints(into);
        IntStream.range(0, (h + BAND - 1) / BAND).parallel().forEach(band -> {
            for (int y = band * BAND, end = Math.min(h, y + BAND); y < end; y++) row(in, out, w, h, y);
        });
        return into;
    }

    private static int[] ints(BufferedImage image) {
        int t = image.getType();
        if (t != BufferedImage.TYPE_INT_RGB && t != BufferedImage.TYPE_INT_ARGB || image.getRaster().getParent() != null)
            throw new IllegalArgumentException("sharpen reads and writes whole INT_RGB or INT_ARGB images, got type " + t);
        return ((DataBufferInt) image.getRaster().getDataBuffer()).getData();
    }

    private static void row(int[] in, int[] out, int w, int h, int y) {
        int o = y * w, up = Math.max(0, y - 1) * w, down = Math.min(h - 1, y + 1) * w;
        out[o] = pixel(in[o], in[o], in[o + Math.min(1, w - 1)], in[up], in[down]);
        for (int x = 1; x < w - 1; x++) out[o + x] = pixel(in[o + x], in[o + x - 1], in[o + x + 1], in[up + x], in[down + x]);
        if (w > 1) out[o + w - 1] = pixel(in[o + w - 1], in[o + w - 2], in[o + w - 1], in[up + w - 1], in[down + w - 1]);
    }

    private static int pixel(int c, int l, int r, int u, int d) {
        return 0xff000000 | channel(c, l, r, u, d, 16) << 16 | channel(c, l, r, u, d, 8) << 8 | channel(c, l, r, u, d, 0);
    }

    /** (12 c - l - r - u - d) / 8 of the channel at {@code shift}, rounded, clamped. */
    static int channel(int c, int l, int r, int u, int d, int shift) {
        int v = 12 * (c >> shift & 0xff) - (l >> shift & 0xff) - (r >> shift & 0xff) - (u >> shift & 0xff) - (d >> shift & 0xff) + 4 >> 3;
        return Math.max(0, Math.min(255, v));
    }
}
