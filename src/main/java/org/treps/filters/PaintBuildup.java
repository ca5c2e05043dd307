package org.treps.filters;

import java.util.List;

/**
 * The seed's height compositor (ridge identification): mixes the stroke's grayscale g with the working
 * value e (an edge or ridge response) by relative weights, m = (wg g + we e) / (wg + we), and scales
 * the mix into the stroke's height band: h = cap(p) m, cap(p) = min + (max - min) f(p), where p is the
 * paint-order position 0..1 and f the buildup function. Later strokes sit higher; {@code invert}
 * uses 1 - p, so later strokes sit lower and push paint into the canvas.
 */
public record PaintBuildup(double grayWeight, double edgeWeight, Function function,
                           double minHeight, double maxHeight, boolean invert) implements StrokeFilter {
    public enum Function {
        LINEAR, QUADRATIC, CUBIC,
        /** ln(1 + 9p) / ln 10: rises fast, then slowly. */
        LOGARITHMIC,
        /** (10^p - 1) / 9: rises slowly, then fast. */
        EXPONENTIAL;

        /** f(p) for p in 0..1; f(0) = 0, f(1) = 1, increasing. */
        public double at(double p) {
            return switch (this) {
                case LINEAR -> p;
                case QUADRATIC -> p * p;
                case CUBIC -> p * p * p;
                case LOGARITHMIC -> Math.log1p(9 * p) / Math.log(10);
                case EXPONENTIAL -> (Math.pow(10, p) - 1) / 9;
            };
        }
    }

    public static final FilterType<PaintBuildup> TYPE = new FilterType<>("PaintBuildup",
            "mix grayscale and edges, scale into a height band rising with paint order", PaintBuildup.class,
            List.of(Param.ofDouble("grayWeight", 0, 1, 0.5, "", "relative weight of the stroke's grayscale"),
                    Param.ofDouble("edgeWeight", 0, 1, 0.5, "", "relative weight of the working value (edges)"),
                    Param.ofEnum("function", Function.class, Function.LINEAR, "how the height cap rises with paint order"),
                    Param.ofDouble("minHeight", 0, 1, 0.2, "", "cap of the first stroke"),
                    Param.ofDouble("maxHeight", 0, 1, 1.0, "", "cap of the last stroke"),
                    Param.ofBoolean("invert", false, "later strokes lower: paint pushed into the canvas")),
            true, false,
            v -> new PaintBuildup((Double) v.get(0), (Double) v.get(1), (Function) v.get(2), (Double) v.get(3), (Double) v.get(4), (Boolean) v.get(5)),
            f -> List.of(f.grayWeight, f.edgeWeight, f.function, f.minHeight, f.maxHeight, f.invert));

    public PaintBuildup {
        if (!(grayWeight >= 0 && grayWeight <= 1 && edgeWeight >= 0 && edgeWeight <= 1 && grayWeight + edgeWeight > 0))
            throw new IllegalArgumentException("weights must lie in 0..1 and not both be 0, were " + grayWeight + ", " + edgeWeight);
        java.util.Objects.requireNonNull(function, "function");
        if (!(minHeight >= 0 && maxHeight <= 1 && minHeight <= maxHeight))
            throw new IllegalArgumentException("need 0 <= minHeight <= maxHeight <= 1, was " + minHeight + ", " + maxHeight);
    }

    public PaintBuildup() {
        this(0.5, 0.5, Function.LINEAR, 0.2, 1.0, false);
    }

    @Override public FilterType<?> type() { return TYPE; }

    /** The height cap of a stroke at paint-order position p. */
    public double cap(double position) {
        double p = invert ? 1 - position : position;
        return minHeight + (maxHeight - minHeight) * function.at(p);
    }

    @Override public StrokeField apply(StrokeField src) {
        float c = (float) cap(src.info().position());
        float wg = (float) (grayWeight / (grayWeight + edgeWeight)), we = (float) (edgeWeight / (grayWeight + edgeWeight));
        float[] g = src.gray(), e = src.value();
        float[] out = new float[g.length];
        for (int i = 0; i < out.length; i++) out[i] = c * Planes.clamp01(wg * g[i] + we * e[i]);
        return src.withValue(out);
    }
}
