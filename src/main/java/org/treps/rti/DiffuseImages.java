package org.treps.rti;

import java.util.stream.IntStream;
import org.treps.compose.colour.Srgb;
import org.treps.compose.colour.SrgbLevelTable;
import org.treps.model.NormalMap;
import org.treps.model.RgbaImage;
import org.treps.render.Light;
import org.treps.render.NormalTexture;

/**
 * The CPU reference renderer's Phong shader specialised to RTI's lighting (one white directional light,
 * ambient 0, diffuse 1, specular 0): {@code clamp(max(n·l, 0) · c)}. The normals are decoded from the same
 * 8-bit texture and normalised once instead of once per light, and every step is the reference's own
 * double arithmetic in the same order, so the images are bit for bit the reference's (DiffuseImagesTest)
 * at a fraction of the cost: 48 lights on 1024x768 would take the general shader several seconds.
 * In linear light (render.Lighting#linearLight, a capture's albedo) the colour is decoded from sRGB first and the
 * product encoded back, {@code srgb(clamp(max(n·l, 0) · lin(c)))}, through the same {@link Srgb} as the reference.
 */
public final class DiffuseImages {
    /** channel byte / 255.0, the reference's own division, looked up */
    private static final double[] UNIT = new double[256];

    static {
        for (int i = 0; i < 256; i++) UNIT[i] = i / 255.0;
    }

    /** channel byte to linear light, the reference's Srgb.linear, looked up the same way */
    private static final double[] LINEAR = new double[256];

    static {
        for (int i = 0; i < 256; i++) LINEAR[i] = Srgb.linear(i);
    }

    private final int width, height;
    private final int[] colour;
    private final double[] normals;
    private final boolean linearLight;
    private final double[] decode;

    /** The colour lit as stored (linear light off); @param colour,normals not modified; same size */
    public DiffuseImages(RgbaImage colour, NormalMap normals) {
        this(colour, normals, false);
    }

    /**
     * @param colour,normals not modified; same size
     * @param linearLight    shade in linear light, as {@link RtiExport#diffuseOnly(Light, boolean)}
     */
    public DiffuseImages(RgbaImage colour, NormalMap normals, boolean linearLight) {
        this.linearLight = linearLight;
        this.decode = linearLight ? LINEAR : UNIT;
        width = colour.width();
        height = colour.height();
        if (!normals.sameSize(width, height))
            throw new IllegalArgumentException("colour is " + width + "x" + height + " but normals are " + normals.width() + "x" + normals.height());
        this.colour = colour.pixels().clone();
        byte[] texture = NormalTexture.encode(normals, 1.0);
        this.normals = new double[texture.length];
        IntStream.range(0, height).parallel().forEach(y -> {
            for (int i = 3 * y * width; i < 3 * (y + 1) * width; i += 3) {
                double x = NormalTexture.fromByte(texture[i]), yy = NormalTexture.fromByte(texture[i + 1]), z = NormalTexture.fromByte(texture[i + 2]);
                double len = Math.sqrt(x * x + yy * yy + z * z);
                if (len == 0) { this.normals[i + 2] = 1; continue; }
                this.normals[i] = x / len;
                this.normals[i + 1] = yy / len;
                this.normals[i + 2] = z / len;
            }
        });
    }

    public int width() { return width; }

    public int height() { return height; }

    /** Row {@code y} under directional light {@code l} into {@code out} (ARGB, {@link #width()} long). */
    public void row(Light l, int y, int[] out) {
        double lx = l.x(), ly = l.y(), lz = l.z();
        for (int x = 0, i = y * width; x < width; x++, i++) {
            int n = 3 * i;
            double nl = normals[n] * lx + normals[n + 1] * ly + normals[n + 2] * lz;
            if (nl <= 0) { out[x] = 0xff000000; continue; }
            int c = colour[i];
            out[x] = 0xff000000 | toByte(nl * decode[c >> 16 & 0xff]) << 16 | toByte(nl * decode[c >> 8 & 0xff]) << 8 | toByte(nl * decode[c & 0xff]);
        }
    }

    /** The whole image under {@code l}. */
    public RgbaImage image(Light l) {
        int[] out = new int[width * height];
        IntStream.range(0, height).parallel().forEach(y -> {
            int[] row = new int[width];
            row(l, y, row);
            System.arraycopy(row, 0, out, y * width, width);
        });
        return new RgbaImage(width, height, out);
    }

    /**
     * The reference's rounding; c is never negative here (n·l > 0). In linear light Srgb.level is the reference's
     * encode-after-clamp and the same rounding in one call, here by its table.
     */
    private int toByte(double c) { return linearLight ? SrgbLevelTable.level(c) : (int) Math.round(Math.min(1, c) * 255); }
}
