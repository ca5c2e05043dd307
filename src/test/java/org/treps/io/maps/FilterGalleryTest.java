package org.treps.io.maps;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.treps.filters.EdgeDetector;
import org.treps.filters.Filter;
import org.treps.filters.FilterType;
import org.treps.filters.Filters;
import org.treps.filters.Grayscale;
import org.treps.filters.NormalMapFilter;
import org.treps.model.YAxis;
import org.treps.filters.NormalsFilter;
import org.treps.filters.StrokeField;
import org.treps.filters.StrokeFilter;
import org.treps.filters.StrokeInfo;
import org.treps.filters.TextureFilter;
import org.treps.io.ImageFiles;
import org.treps.model.HeightMap;
import org.treps.model.NormalMap;
import org.treps.model.RgbaImage;

/**
 * The pictures in docs/filters.md: each filter at its defaults on one sample stroke, input on the left,
 * output on the right. Always checks the pictures can be made; writes them to docs/images/ only with
 * {@code -Dtreps.docs.images=true}.
 */
class FilterGalleryTest {
    static final int W = 120, H = 60;

    /** An elongated dab with bristle streaks and a soft edge, orange over transparent. */
    static RgbaImage sampleStroke() {
        int[] px = new int[W * H];
        for (int y = 0; y < H; y++)
            for (int x = 0; x < W; x++) {
                double u = (x - (W - 1) / 2.0) / (W * 0.45), v = (y - (H - 1) / 2.0) / (H * 0.38);
                double d = Math.sqrt(u * u + v * v);
                double alpha = Math.max(0, Math.min(1, (1 - d) * 5));
                double shade = 0.7 + 0.3 * Math.sin(v * 14 + 2 * u) * Math.cos(u * 3);
                int r = (int) (230 * shade), g = (int) (140 * shade), b = (int) (50 * shade);
                px[y * W + x] = (int) Math.round(alpha * 255) << 24 | r << 16 | g << 8 | b;
            }
        return new RgbaImage(W, H, px);
    }

    @Test
    void every_filter_has_a_picture() {
        boolean write = Boolean.getBoolean("treps.docs.images");
        RgbaImage stroke = sampleStroke();
        StrokeField colour = StrokeField.of(stroke, new StrokeInfo(0, 9, 10));
        StrokeField gray = new Grayscale().apply(colour);
        StrokeField edges = new EdgeDetector().apply(gray);
        int made = 0;
        for (FilterType<?> type : Filters.all()) {
            Filter f = showcase(type);
            RgbaImage left, right;
            if (f instanceof Grayscale g) {
                left = overGray(stroke);
                right = gray(g.apply(colour).value());
            } else if (f instanceof NormalMapFilter nm) {
                left = gray(gray.value());
                right = normals(nm.normals(new HeightMap(W, H, gray.value().clone())));
            } else if (f instanceof StrokeFilter sf && type.stroke()) {
                StrokeField in = type.name().equals("PaintBuildup") ? edges : gray;
                left = gray(in.value());
                right = gray(sf.apply(in).value());
            } else {
                left = gray(gray.value());
                right = gray(((TextureFilter) f).apply(new HeightMap(W, H, gray.value().clone())).data());
            }
            if (f instanceof NormalsFilter nf) {
                NormalMap n = new NormalMapFilter().normals(new HeightMap(W, H, gray.value().clone()));
                left = side(left, normals(n));
                right = side(right, normals(nf.apply(n)));
            }
            RgbaImage picture = side(left, right);
            assertThat(picture.width()).isGreaterThan(W);
            if (write) ImageFiles.writePng(picture, Path.of("docs/images/filter-" + type.name() + ".png"));
            made++;
        }
        assertThat(made).isEqualTo(Filters.all().size());
    }

    /** The defaults, except where they change nothing visible. */
    static Filter showcase(FilterType<?> type) {
        return switch (type.name()) {
            case "Blur" -> new org.treps.filters.Blur(3, org.treps.filters.Blur.Weighting.GAUSSIAN);
            case "ScaleOffset" -> new org.treps.filters.ScaleOffset(2, -0.3);
            case "Clamp" -> new org.treps.filters.Clamp(0.2, 0.5);
            case "Threshold" -> new org.treps.filters.Threshold(0.4);
            default -> type.defaults();
        };
    }

    private static RgbaImage gray(float[] v) {
        int[] px = new int[v.length];
        for (int i = 0; i < v.length; i++) {
            int c = Math.round(Math.max(0, Math.min(1, v[i])) * 255);
            px[i] = 0xFF000000 | c << 16 | c << 8 | c;
        }
        return new RgbaImage(W, H, px);
    }

    private static RgbaImage normals(NormalMap n) {
        return ImageFiles.toRgba(NormalMapFiles.toImage(n, YAxis.UP, 8));
    }

    /** The stroke over a mid-gray canvas, so its transparency shows. */
    private static RgbaImage overGray(RgbaImage s) {
        int[] px = new int[s.pixels().length];
        for (int i = 0; i < px.length; i++) {
            int p = s.pixels()[i];
            float a = (p >>> 24) / 255f;
            int r = Math.round(((p >> 16) & 0xFF) * a + 128 * (1 - a)), g = Math.round(((p >> 8) & 0xFF) * a + 128 * (1 - a)),
                    b = Math.round((p & 0xFF) * a + 128 * (1 - a));
            px[i] = 0xFF000000 | r << 16 | g << 8 | b;
        }
        return new RgbaImage(s.width(), s.height(), px);
    }

    /** Two images side by side with a 4-pixel white gap. */
    private static RgbaImage side(RgbaImage a, RgbaImage b) {
        int w = a.width() + 4 + b.width(), h = Math.max(a.height(), b.height());
        RgbaImage out = new RgbaImage(w, h);
        java.util.Arrays.fill(out.pixels(), 0xFFFFFFFF);
        for (int y = 0; y < a.height(); y++) System.arraycopy(a.pixels(), y * a.width(), out.pixels(), y * w, a.width());
        for (int y = 0; y < b.height(); y++) System.arraycopy(b.pixels(), y * b.width(), out.pixels(), y * w + a.width() + 4, b.width());
        return out;
    }
}
