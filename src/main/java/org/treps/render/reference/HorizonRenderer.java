package org.treps.render.reference;

import java.util.List;
import java.util.stream.IntStream;
import org.treps.model.NormalMap;
import org.treps.model.RgbaImage;
import org.treps.render.CanvasSpace;
import org.treps.render.Light;
import org.treps.render.Lighting;
import org.treps.render.NormalTexture;
import org.treps.render.Relief;
import org.treps.render.ReliefMaps;
import org.treps.render.Shading;

/**
 * The reference's shading equations ({@link PixelShader}) with the relief the GPU hosts draw: shadows and ambient
 * occlusion read from the baked horizon map as lit.glsl's {@code lightVisible} reads them, instead of
 * {@link ReliefTracer}'s ray march. The march tests 16 rays of some hundred steps per light and pixel (about 15 s of
 * CPU for the 1024x768 sample); a horizon lookup is a handful of multiplications, so the designer's Lit preview can
 * afford it on every change. It is a fast path, not the truth: the tests hold it to {@link ReferenceRenderer} within a
 * stated tolerance, and the reference stays what the GPU hosts are held to. Rows run in parallel and ask a
 * {@link CancelToken} before each. No parallax (the preview is head-on).
 */
public final class HorizonRenderer {
    /** The horizon sine of each stored byte, {@code (b/255)²}: the bake stores the square root (HorizonMap). */
    private static final double[] SINE = new double[256];
    static {
        for (int b = 0; b < 256; b++) SINE[b] = (b / 255.0) * (b / 255.0);
    }
    /** Azimuths 0..3 as image directions (x right, y down); 4..7 are the same turned half a circle. */
    private static final double H = Math.sqrt(0.5);
    private static final double[] COS = {1, H, 0, -H}, SIN = {0, H, 1, H};

    private HorizonRenderer() {}

    /**
     * Shades {@code colour} with {@code normals} (neither modified, same size) under {@code lighting}; with
     * {@code relief} (null: none) it casts shadows and occlusion as {@code shape} asks, from {@code relief}'s horizons.
     * Without relief the pixels are exactly {@link ReferenceRenderer#render(RgbaImage, NormalMap, Shading, Lighting)}'s.
     *
     * @throws RenderCancelledException when {@code token} is cancelled before the last row
     */
    public static RgbaImage render(RgbaImage colour, NormalMap normals, ReliefMaps relief, Relief shape,
                                   Shading shading, Lighting lighting, CancelToken token) {
        int w = colour.width(), h = colour.height();
        if (!normals.sameSize(w, h))
            throw new IllegalArgumentException("colour is " + w + "x" + h + " but normals are " + normals.width() + "x" + normals.height());
        if (shading == Shading.GOURAUD) return ReferenceRenderer.render(colour, normals, shading, lighting);   // no shader, no relief, cheap
        boolean withRelief = relief != null && shape.usesHeight() && shading != Shading.FLAT;
        if (withRelief && shape.eye() != null)
            throw new IllegalArgumentException("the horizon renderer draws no parallax; use ReferenceRenderer for an eye at " + shape.eye());
        if (withRelief && !relief.heights().sameSize(w, h))
            throw new IllegalArgumentException("colour is " + w + "x" + h + " but the relief is " + relief.heights());
        CanvasSpace space = CanvasSpace.of(w, h);
        byte[] texture = NormalTexture.encode(normals, 1.0);
        PixelShader shader = new PixelShader(shading, lighting, space);
        int[] px = colour.pixels(), out = new int[w * h];
        if (!withRelief) {
            IntStream.range(0, h).parallel().forEach(y -> {
                token.beforeRow(y);
                for (int x = 0, i = y * w; x < w; x++, i++) out[i] = shader.shade(px[i], texture, 3 * i, (x + 0.5) / w, (y + 0.5) / h);
                token.rowDone(y);
            });
            return new RgbaImage(w, h, out);
        }
        List<Light> lights = lighting.shadedLights();
        double[][] positions = lights.stream().map(space::light).toArray(double[][]::new);
        float[] heights = relief.heights().data();
        int[] lowWords = relief.horizons().lowAzimuths(), highWords = relief.horizons().highAzimuths();
        double depthWidths = relief.depthInCanvasWidths();
        IntStream.range(0, h).parallel().forEach(y -> {
            token.beforeRow(y);
            double[] visible = new double[lights.size()], low = new double[4], high = new double[4];
            for (int x = 0, i = y * w; x < w; x++, i++) {
                int lo = lowWords[i], hi = highWords[i];
                double sum = 0;
                for (int k = 0; k < 4; k++) {
                    // R, G, B, A hold azimuths 0, 1, 2, 3 (and 4..7 in the second word): HorizonMap.SHIFTS
                    int shift = k == 3 ? 24 : 16 - 8 * k;
                    low[k] = SINE[lo >>> shift & 0xff];
                    high[k] = SINE[hi >>> shift & 0xff];
                    sum += low[k] + high[k];
                }
                double u = (x + 0.5) / w, v = (y + 0.5) / h, z = heights[i] * depthWidths;
                double[] p = space.point(u, v, z);
                for (int k = 0; k < positions.length; k++) {
                    if (!shape.shadows()) { visible[k] = 1; continue; }
                    double[] lp = positions[k];
                    if (lights.get(k).directional()) visible[k] = lightVisible(lp[0], lp[1], lp[2], 1, low, high, shape.lightSize());
                    else {
                        double tx = lp[0] - p[0], ty = lp[1] - p[1], tz = lp[2] - p[2];
                        visible[k] = lightVisible(tx, ty, tz, Math.sqrt(tx * tx + ty * ty + tz * tz), low, high, shape.lightSize());
                    }
                }
                double open = shape.occlusion() ? 1 - sum / 8 : 1;
                out[i] = shader.shade(px[i], texture, 3 * i, u, v, z, open, visible);
            }
            token.rowDone(y);
        });
        return new RgbaImage(w, h, out);
    }

    /**
     * lit.glsl's lightVisible: how much of a light of diameter {@code lightSize} (canvas widths) at {@code (tx, ty, tz)}
     * from the point (canvas space, y up; distance {@code d}, 1 for a direction) shows above the horizon, interpolated
     * between the two baked azimuths nearest the light's with weights sin(45° − angle), over a smoothstep penumbra as
     * wide as the light's angular size plus the floor that hides the 8-bit horizons.
     */
    static double lightVisible(double tx, double ty, double tz, double d, double[] low, double[] high, double lightSize) {
        double len = Math.sqrt(Math.max(tx * tx + ty * ty, 1e-12));
        double dx = tx / len, dy = -ty / len;   // the image azimuth, y down
        double weighted = 0, weights = 0;
        for (int k = 0; k < 4; k++) {
            double cos = dx * COS[k] + dy * SIN[k], sin = Math.abs(dy * COS[k] - dx * SIN[k]);
            double wLow = Math.max(cos - sin, 0), wHigh = Math.max(-cos - sin, 0);
            weighted += low[k] * wLow + high[k] * wHigh;
            weights += wLow + wHigh;
        }
        // a light straight above has no azimuth: every weight is 0, the horizon 0, and the light shows
        double horizon = weighted / Math.max(weights, 1e-6);
        double r = 0.5 * lightSize / d + 0.004;
        double t = Math.max(0, Math.min(1, (tz / d - horizon + r) / (2 * r)));
        return t * t * (3 - 2 * t);
    }
}
