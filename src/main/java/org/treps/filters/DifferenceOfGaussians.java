package org.treps.filters;

import java.util.List;

/**
 * Ridges of width about sigmaSmall: blur(sigmaSmall) - blur(sigmaLarge), negatives dropped, divided by
 * the largest difference (an all-flat field gives 0). Gaussian kernels of radius ceil(3 sigma), edges clamp.
 */
public record DifferenceOfGaussians(double sigmaSmall, double sigmaLarge) implements PlaneFilter {
    public static final double MAX_SIGMA = 32;

    public static final FilterType<DifferenceOfGaussians> TYPE = new FilterType<>("DifferenceOfGaussians",
            "blur(sigmaSmall) - blur(sigmaLarge), normalised", DifferenceOfGaussians.class,
            List.of(Param.ofDouble("sigmaSmall", 0.1, MAX_SIGMA, 1.0, "px", "sigma of the narrow Gaussian"),
                    Param.ofDouble("sigmaLarge", 0.1, MAX_SIGMA, 2.0, "px", "sigma of the wide Gaussian, more than sigmaSmall")),
            true, true, v -> new DifferenceOfGaussians((Double) v.get(0), (Double) v.get(1)),
            f -> List.of(f.sigmaSmall, f.sigmaLarge));

    public DifferenceOfGaussians {
        if (!(sigmaSmall >= 0.1 && sigmaLarge > sigmaSmall && sigmaLarge <= MAX_SIGMA))
            throw new IllegalArgumentException("need 0.1 <= sigmaSmall < sigmaLarge <= " + (int) MAX_SIGMA
                    + ", was " + sigmaSmall + ", " + sigmaLarge);
    }

    public DifferenceOfGaussians() {
        this(1.0, 2.0);
    }

    @Override public FilterType<?> type() { return TYPE; }

    @Override public float[] applyToPlane(float[] src, int w, int h) {
        float[] a = Planes.separable(src, w, h, Planes.gaussian(sigmaSmall), Edges.CLAMP);
        float[] b = Planes.separable(src, w, h, Planes.gaussian(sigmaLarge), Edges.CLAMP);
        for (int i = 0; i < a.length; i++) a[i] -= b[i];
        return Planes.normaliseByMax(a);
    }
}
