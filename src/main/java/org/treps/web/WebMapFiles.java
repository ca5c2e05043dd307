package org.treps.web;

import java.nio.file.Path;
import org.treps.compose.relief.HorizonBands;
import org.treps.io.ImageFiles;
import org.treps.io.maps.HeightMapFiles;
import org.treps.io.maps.NormalMapFiles;
import org.treps.model.BadInputException;
import org.treps.model.RgbaImage;
import org.treps.model.YAxis;

/**
 * A large canvas's maps read from files (render's {@code --colour}, {@code --normal}, {@code --height}) for its web
 * page, checked as the other commands check them but held as their files' samples: RGB bytes, the normal map's
 * samples, the height map's 16-bit raster (8 or 9 bytes a texel, where the colour image, the unit normals and the
 * float heights take 20 and their horizons 12 more). The tiles take them a band of rows at a time
 * ({@link WebTiles}), their horizons baked as they go ({@link HorizonBands}), to the same bytes as the maps held whole.
 */
public final class WebMapFiles {
    private final int width, height;
    private final byte[] rgb;
    private final NormalMapFiles.Rows normals;
    private final HeightMapFiles.Rows heights;
    private final double depthPx;

    private WebMapFiles(int width, int height, byte[] rgb, NormalMapFiles.Rows normals, HeightMapFiles.Rows heights, double depthPx) {
        this.width = width;
        this.height = height;
        this.rgb = rgb;
        this.normals = normals;
        this.heights = heights;
        this.depthPx = depthPx;
    }

    /**
     * Reads {@code colour}, {@code normal} (y up unless its PNG says otherwise) and {@code height} (null: no relief),
     * the relief standing {@code depthPx} pixels; refuses maps of different sizes and a normal map that is not one,
     * as {@code render} does.
     */
    public static WebMapFiles open(Path colour, Path normal, Path height, double depthPx) {
        RgbaImage c = ImageFiles.read(colour);
        int w = c.width(), h = c.height();
        int[] size = ImageFiles.size(normal);
        if (size[0] != w || size[1] != h)
            throw new BadInputException(normal, "normal map is " + size[0] + "x" + size[1] + " but the colour image "
                    + colour.getFileName() + " is " + w + "x" + h);
        byte[] rgb = WebMaps.rgb(c);
        c = null;  // the ARGB image is four bytes a texel where the page takes three
        NormalMapFiles.Rows n = NormalMapFiles.open(normal, w, h, YAxis.UP);
        HeightMapFiles.Rows hm = height == null ? null : HeightMapFiles.open(height, w, h);
        return new WebMapFiles(w, h, rgb, n, hm, depthPx);
    }

    public int width() { return width; }
    public int height() { return height; }

    /** Whether there is a height map (and so shadows, occlusion and parallax). */
    public boolean relief() { return heights != null; }

    /** How many pixels a height of 1 stands. */
    public double depthPx() { return depthPx; }

    /** One pass over the rows from the top; the horizons that look down the image are baked first, whole. */
    WebTiles.Rows rows() {
        HorizonBands horizons = heights == null ? null : new HorizonBands(width, height, depthPx, heights::decode, WebTiles.BAND);
        return new WebTiles.Rows() {
            int y;

            @Override public int width() { return width; }
            @Override public int height() { return height; }
            @Override public boolean relief() { return heights != null; }

            @Override public void next(WebTiles.Band band) {
                int n = Math.min(WebTiles.BAND, height - y);
                for (int i = 0, o = 3 * y * width, m = n * width; i < m; i++, o += 3)
                    band.colour[i] = 0xFF000000 | (rgb[o] & 0xff) << 16 | (rgb[o + 1] & 0xff) << 8 | rgb[o + 2] & 0xff;
                normals.decode(y, y + n, band.normals);
                if (horizons != null) {
                    heights.decode(y, y + n, band.heights);
                    horizons.next(band.low, band.high);
                }
                band.rows = n;
                y += n;
            }
        };
    }
}
