package org.treps.web;

import java.nio.file.Path;
import org.treps.compose.relief.HorizonBands;
import org.treps.io.ImageFiles;
import org.treps.io.PngRgbRows;
import org.treps.io.maps.HeightMapFiles;
import org.treps.io.maps.NormalMapFiles;
import org.treps.io.maps.NormalMapRows;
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
    /** The colour read from its file a row at a time, or (another kind of file) held: its RGB, rows {@link #stride} bytes apart from {@link #offset}. */
    private final PngRgbRows colourRows;
    private final byte[] rgb;
    private final int stride, offset;
    private final NormalMapRows normals;
    private final HeightMapFiles.Rows heights;
    private final double depthPx;

    private WebMapFiles(int width, int height, PngRgbRows colourRows, byte[] rgb, int stride, int offset, NormalMapRows normals,
                        HeightMapFiles.Rows heights, double depthPx) {
        this.width = width;
        this.height = height;
        this.colourRows = colourRows;
        this.rgb = rgb;
        this.stride = stride;
        this.offset = offset;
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
        int[] cs = ImageFiles.size(colour);
        int w = cs[0], h = cs[1];
        // an 8-bit RGB PNG is read as the tiles go (its rows are the pixels ImageFiles.read decodes); any other image is held, 3 bytes a texel
        PngRgbRows stream = PngRgbRows.open(colour);
        if (stream != null && (stream.width() != w || stream.height() != h)) {
            stream.close();
            stream = null;
        }
        byte[] rgb = null;
        int stride = 0, offset = 0;
        if (stream == null) {
            RgbaImage c = ImageFiles.read(colour);
            w = c.width();
            h = c.height();
            rgb = WebMaps.rgb(c);
            stride = 3 * w;
        }
        try {
            int[] size = ImageFiles.size(normal);
            if (size[0] != w || size[1] != h)
                throw new BadInputException(normal, "normal map is " + size[0] + "x" + size[1] + " but the colour image "
                        + colour.getFileName() + " is " + w + "x" + h);
            NormalMapRows n = NormalMapFiles.stream(normal, w, h, YAxis.UP);
            HeightMapFiles.Rows hm = height == null ? null : HeightMapFiles.open(height, w, h);
            return new WebMapFiles(w, h, stream, rgb, stride, offset, n, hm, depthPx);
        } catch (RuntimeException e) {
            if (stream != null) stream.close();
            throw e;
        }
    }

    public int width() { return width; }
    public int height() { return height; }

    /** Whether there is a height map (and so shadows, occlusion and parallax). */
    public boolean relief() { return heights != null; }

    /** How many pixels a height of 1 stands. */
    public double depthPx() { return depthPx; }

    /**
     * The one pass over the rows, from the top (the colour and normal files are read as it goes); the horizons that look
     * down the image are baked first, whole.
     */
    WebTiles.Rows rows() {
        HorizonBands horizons = heights == null ? null : new HorizonBands(width, height, depthPx, heights::decode, WebTiles.BAND);
        return new WebTiles.Rows() {
            final byte[] row = new byte[3 * width];
            int y;

            @Override public int width() { return width; }
            @Override public int height() { return height; }
            @Override public boolean relief() { return heights != null; }

            @Override public void next(WebTiles.Band band) {
                int n = Math.min(WebTiles.BAND, height - y);
                for (int r = 0; r < n; r++) {
                    byte[] from = rgb;
                    int o = (y + r) * stride + offset;
                    if (colourRows != null) {
                        colourRows.next(row, 0);
                        from = row;
                        o = 0;
                    }
                    for (int x = 0, i = r * width; x < width; x++, i++, o += 3)
                        band.colour[i] = 0xFF000000 | (from[o] & 0xff) << 16 | (from[o + 1] & 0xff) << 8 | from[o + 2] & 0xff;
                }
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
