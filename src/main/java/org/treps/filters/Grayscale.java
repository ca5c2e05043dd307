package org.treps.filters;

import java.util.List;
import org.treps.model.DeepImage;
import org.treps.model.HeightMap;
import org.treps.model.RgbaImage;

/**
 * Turns a stroke's colour into its first height guess: the average of R, G and B (the seed's), or the
 * Rec. 709 luminance. Seen over black, so transparent pixels are 0. On a height map it changes
 * nothing: a height map is already gray (a plain image's start height is its grayscale).
 */
public record Grayscale(Mode mode) implements StrokeFilter, TextureFilter {
    public enum Mode {
        AVERAGE(1 / 3f, 1 / 3f, 1 / 3f),
        LUMINANCE(0.2126f, 0.7152f, 0.0722f);

        private final float r, g, b;

        Mode(float r, float g, float b) {
            this.r = r;
            this.g = g;
            this.b = b;
        }

        /** Gray 0..1 of each pixel, times its alpha. */
        public float[] gray(RgbaImage image) {
            int[] px = image.pixels();
            float[] out = new float[px.length];
            float scale = 1f / (255f * 255f);
            for (int i = 0; i < px.length; i++) {
                int p = px[i];
                float v = r * ((p >> 16) & 0xFF) + g * ((p >> 8) & 0xFF) + b * (p & 0xFF);
                out[i] = Math.min(1f, v * (p >>> 24) * scale);
            }
            return out;
        }

        /** As {@link #gray(RgbaImage)} at the image's full depth (a 16-bit photo keeps 65536 levels). */
        public float[] gray(DeepImage image) {
            int n = image.width() * image.height();
            float[] out = new float[n];
            boolean gray = image.isGray(), alpha = image.hasAlpha();
            int alphaBand = gray ? 1 : 3;
            double scale = 1.0 / 65535;
            if (gray && !alpha) {
                // a 16-bit height map, the common case: the same expression as below without its per-pixel branches, and with a
                // comparison for Math.min (a sample is 0..65535, never NaN or -0): C1, which runs `treps mesh`, calls that
                for (int i = 0; i < n; i++) {
                    double v = image.sample(i, 0) * scale;
                    out[i] = (float) (v < 1 ? v : 1);
                }
                return out;
            }
            for (int i = 0; i < n; i++) {
                double v = gray ? image.sample(i, 0) : r * image.sample(i, 0) + g * image.sample(i, 1) + b * image.sample(i, 2);
                v *= scale;
                if (alpha) v *= image.sample(i, alphaBand) * scale;
                out[i] = (float) Math.min(1, v);
            }
            return out;
        }
    }

    public static final FilterType<Grayscale> TYPE = new FilterType<>("Grayscale",
            "colour to gray: average of R,G,B or luminance", Grayscale.class,
            List.of(Param.ofEnum("mode", Mode.class, Mode.AVERAGE, "average (the seed's) or Rec. 709 luminance")),
            true, true, v -> new Grayscale((Mode) v.get(0)), f -> List.of(f.mode));

    public Grayscale {
        java.util.Objects.requireNonNull(mode, "mode");
    }

    public Grayscale() {
        this(Mode.AVERAGE);
    }

    @Override public FilterType<?> type() { return TYPE; }

    @Override public StrokeField apply(StrokeField src) {
        return src.withGray(mode.gray(src.colour()));
    }

    @Override public HeightMap apply(HeightMap src) {
        return src.copy();
    }
}
