package org.treps.web;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.treps.compose.relief.HorizonMap;
import org.treps.io.Json;
import org.treps.model.HeightMap;
import org.treps.model.NormalMap;
import org.treps.model.RgbaImage;
import org.treps.render.NormalTexture;
import org.treps.render.ReliefMaps;
import org.treps.render.TextureFit;

/**
 * Writes a large canvas's tile scripts (WebPyramid) from its full-resolution rows, read once from the top a band at a
 * time: each level of detail keeps only the rows of the tile row it is filling, as the bytes its PNGs take, and hands
 * every pair of its rows, shrunk as {@link WebScene#shrunk} shrinks (the same box filter on the same blocks), to the
 * next level. Holding every level whole took a 16k painting's export to a 12 GB heap (docs/performance.md); the tiles
 * are the same bytes either way (WebTilesTest holds them to the whole-level export).
 */
final class WebTiles {
    /** Rows a band carries: small beside a tile (so a level holds little more than its tile row), large enough to amortise a call. */
    static final int BAND = 64;

    private WebTiles() {}

    /** Rows of one level, from the arrays' starts: ARGB colour, unit normals, heights and horizon words (null without relief). */
    static final class Band {
        final int width;
        int rows;
        final int[] colour;
        final float[] normals, heights;
        final int[] low, high;

        Band(int width, int rows, int[] colour, float[] normals, float[] heights, int[] low, int[] high) {
            this.width = width;
            this.rows = rows;
            this.colour = colour;
            this.normals = normals;
            this.heights = heights;
            this.low = low;
            this.high = high;
        }

        /** Room for {@code capacity} rows. */
        static Band empty(int width, int capacity, boolean relief) {
            int n = width * capacity;
            return new Band(width, 0, new int[n], new float[3 * n], relief ? new float[n] : null, relief ? new int[n] : null, relief ? new int[n] : null);
        }

        boolean relief() { return heights != null; }

        /** Appends {@code in}'s rows (of the same width) after this band's. */
        void append(Band in) {
            int at = rows * width, n = in.rows * width;
            System.arraycopy(in.colour, 0, colour, at, n);
            System.arraycopy(in.normals, 0, normals, 3 * at, 3 * n);
            if (relief()) {
                System.arraycopy(in.heights, 0, heights, at, n);
                System.arraycopy(in.low, 0, low, at, n);
                System.arraycopy(in.high, 0, high, at, n);
            }
            rows += in.rows;
        }

        /** The first {@code n} rows shrunk by 2 (TextureFit's box filter, a partial block at the band's end as at a map's edge). */
        Band shrunk(int n) {
            int m = n * width;
            RgbaImage c = TextureFit.shrink(new RgbaImage(width, n, Arrays.copyOf(colour, m)), 2);
            NormalMap nm = TextureFit.shrink(new NormalMap(width, n, Arrays.copyOf(normals, 3 * m)), 2);
            if (!relief()) return new Band(c.width(), c.height(), c.pixels(), nm.data(), null, null, null);
            HeightMap h = TextureFit.shrink(new HeightMap(width, n, Arrays.copyOf(heights, m)), 2);
            int[] lo = TextureFit.shrink(new RgbaImage(width, n, Arrays.copyOf(low, m)), 2).pixels();
            int[] hi = TextureFit.shrink(new RgbaImage(width, n, Arrays.copyOf(high, m)), 2).pixels();
            return new Band(c.width(), c.height(), c.pixels(), nm.data(), h.data(), lo, hi);
        }

        /** Drops the first {@code n} rows. */
        void drop(int n) {
            int from = n * width, keep = (rows - n) * width;
            System.arraycopy(colour, from, colour, 0, keep);
            System.arraycopy(normals, 3 * from, normals, 0, 3 * keep);
            if (relief()) {
                System.arraycopy(heights, from, heights, 0, keep);
                System.arraycopy(low, from, low, 0, keep);
                System.arraycopy(high, from, high, 0, keep);
            }
            rows -= n;
        }
    }

    /** A canvas's full-resolution rows, top to bottom. */
    interface Rows {
        int width();
        int height();
        boolean relief();

        /** Fills {@code band} (from its arrays' starts, at most {@link #BAND} rows) with the next rows; 0 rows at the end. */
        void next(Band band);
    }

    /** The scene of the coarsest level (for the overview), from its maps and the depth at its size. */
    interface Scenes {
        WebScene of(RgbaImage colour, NormalMap normals, ReliefMaps relief);
    }

    /** The rows of a scene held whole. */
    static Rows rows(WebScene scene) {
        int w = scene.colour().width(), h = scene.colour().height();
        ReliefMaps relief = scene.relief();
        return new Rows() {
            int y;

            @Override public int width() { return w; }
            @Override public int height() { return h; }
            @Override public boolean relief() { return relief != null; }

            @Override public void next(Band band) {
                int n = Math.min(BAND, h - y), at = y * w, m = n * w;
                System.arraycopy(scene.colour().pixels(), at, band.colour, 0, m);
                System.arraycopy(scene.normals().data(), 3 * at, band.normals, 0, 3 * m);
                if (relief != null) {
                    System.arraycopy(relief.heights().data(), at, band.heights, 0, m);
                    System.arraycopy(relief.horizons().lowAzimuths(), at, band.low, 0, m);
                    System.arraycopy(relief.horizons().highAzimuths(), at, band.high, 0, m);
                }
                band.rows = n;
                y += n;
            }
        };
    }

    /**
     * Writes every level's tile scripts into {@code dir} from {@code rows}; returns the coarsest level as a scene
     * ({@code scenes}), its relief at {@code depthPx} shrunk with it (its occlusion map, which the page never takes, zero).
     */
    static WebScene write(Path dir, Rows rows, boolean fullHorizons, double depthPx, Scenes scenes) throws IOException {
        List<WebPyramid.Level> layout = WebPyramid.levels(rows.width(), rows.height());
        List<Level> levels = new ArrayList<>();
        for (int i = 0; i < layout.size(); i++) levels.add(new Level(dir, layout.get(i), rows.relief(), fullHorizons, i == layout.size() - 1));
        for (int i = 0; i + 1 < levels.size(); i++) levels.get(i).next = levels.get(i + 1);
        Band band = Band.empty(rows.width(), BAND, rows.relief());
        for (int y = 0; y < rows.height(); y += band.rows) {
            rows.next(band);
            if (band.rows <= 0) throw new IllegalStateException("the canvas's rows ended at " + y + " of " + rows.height());
            levels.get(0).accept(band);
        }
        for (Level l : levels)
            if (l.tileRow != l.tileRows.size()) throw new IllegalStateException("level " + l.layout.factor() + " wrote " + l.tileRow + " of its tile rows");
        Level last = levels.get(levels.size() - 1);
        double depth = depthPx;
        for (int i = 1; i < levels.size(); i++) depth /= 2;
        Band whole = last.whole;
        int w = last.layout.width(), h = last.layout.height();
        ReliefMaps relief = !whole.relief() ? null : new ReliefMaps(new HeightMap(w, h, whole.heights),
                new HorizonMap(w, h, depth, whole.low, whole.high, new float[w * h]));
        return scenes.of(new RgbaImage(w, h, whole.colour), new NormalMap(w, h, whole.normals), relief);
    }

    /**
     * One level of detail: its tile row's rows as the colour and normal PNGs take them, each tile's horizons as they are
     * shrunk (a word a block, not a texel), the rows waiting to be shrunk into the next level.
     */
    private static final class Level {
        final Path dir;
        final WebPyramid.Level layout;
        final List<List<WebPyramid.Tile>> tileRows = new ArrayList<>();
        final int width, normalChannels, horizonLevels, horizonFactor;
        final boolean relief;
        /** Level rows [start, end) as the tiles' PNGs take them: RGB, and the normal (RGBA with the height). */
        final byte[] rgb, normal;
        int start, end, tileRow;
        /** The horizons of the tiles of the tile rows being filled (the current one and, where they overlap, the next), by tile row. */
        final Horizons[][] horizons;
        Level next;
        /** Rows not yet shrunk into {@link #next} (at most one left over between bands). */
        final Band pending;
        /** The coarsest level whole, for the overview (null for the others). */
        final Band whole;

        Level(Path dir, WebPyramid.Level layout, boolean relief, boolean fullHorizons, boolean coarsest) {
            this.dir = dir;
            this.layout = layout;
            this.relief = relief;
            this.width = layout.width();
            int w = layout.width(), h = layout.height();
            // as WebMaps.Level.of chooses them for the whole level
            this.horizonLevels = fullHorizons ? 256 : WebMaps.horizonLevels(w, h);
            this.horizonFactor = fullHorizons ? 1 : WebMaps.horizonFactor(w, h);
            this.normalChannels = relief ? 4 : 3;
            int span = 0;
            for (WebPyramid.Tile t : layout.tiles()) {
                if (tileRows.isEmpty() || tileRows.get(tileRows.size() - 1).get(0).y0() != t.y0()) tileRows.add(new ArrayList<>());
                tileRows.get(tileRows.size() - 1).add(t);
                span = Math.max(span, t.y1() - t.y0());
            }
            horizons = new Horizons[tileRows.size()][];
            int capacity = (span + BAND + 1) * w;
            rgb = new byte[3 * capacity];
            normal = new byte[normalChannels * capacity];
            pending = coarsest ? null : Band.empty(w, BAND + 1, relief);
            whole = coarsest ? Band.empty(w, h, relief) : null;
        }

        void accept(Band in) throws IOException {
            int at = (end - start) * width;
            for (int i = 0, n = in.rows * width; i < n; i++) {
                int c = in.colour[i], o = at + i;
                rgb[3 * o] = (byte) (c >> 16);
                rgb[3 * o + 1] = (byte) (c >> 8);
                rgb[3 * o + 2] = (byte) c;
                int p = NormalTexture.packed(in.normals, 3 * i, 1.0), q = normalChannels * o;
                normal[q] = (byte) (p >> 16);
                normal[q + 1] = (byte) (p >> 8);
                normal[q + 2] = (byte) p;
                if (relief) normal[q + 3] = ReliefMaps.heightByte(in.heights[i]);
            }
            if (relief)
                for (int r = 0; r < in.rows; r++) {
                    int y = end + r;
                    for (int tr = tileRow; tr < tileRows.size() && tileRows.get(tr).get(0).y0() <= y; tr++) {
                        if (y >= tileRows.get(tr).get(0).y1()) continue;
                        if (horizons[tr] == null) {
                            horizons[tr] = new Horizons[tileRows.get(tr).size()];
                            for (int k = 0; k < horizons[tr].length; k++) horizons[tr][k] = new Horizons(tileRows.get(tr).get(k), horizonFactor);
                        }
                        for (Horizons hz : horizons[tr]) hz.add(y, in.low, in.high, r * width);
                    }
                }
            end += in.rows;
            writeTileRows();
            if (whole != null) whole.append(in);
            if (next != null) {
                pending.append(in);
                // pairs of rows, counted from the level's top, shrink into one; the last row of an odd level alone
                int n = end == layout.height() ? pending.rows : pending.rows / 2 * 2;
                if (n > 0) {
                    next.accept(pending.shrunk(n));
                    pending.drop(n);
                }
            }
        }

        private void writeTileRows() throws IOException {
            while (tileRow < tileRows.size() && tileRows.get(tileRow).get(0).y1() <= end) {
                WebMaps.Level samples = new WebMaps.Level(width, end - start, rgb, normal, normalChannels, null, null, horizonLevels, horizonFactor, false);
                List<WebPyramid.Tile> row = tileRows.get(tileRow);
                for (int k = 0; k < row.size(); k++) {
                    WebPyramid.Tile t = row.get(k);
                    Horizons hz = relief ? horizons[tileRow][k] : null;
                    Files.writeString(dir.resolve(t.script()), "// one tile of the painting's level of detail " + layout.factor() + " (maps.js lists them)\ntrepsTile("
                            + Json.writeCompact(t.id()).trim() + ", " + Json.writeCompact(samples.maps(t.x0(), t.y0() - start, t.x1(), t.y1() - start,
                            hz == null ? null : hz.low(), hz == null ? null : hz.high())).trim() + ");\n", StandardCharsets.UTF_8);
                }
                horizons[tileRow] = null;
                tileRow++;
                if (tileRow < tileRows.size()) drop(tileRows.get(tileRow).get(0).y0());
            }
        }

        /** Forgets the rows above {@code row}. */
        private void drop(int row) {
            int from = (row - start) * width, keep = (end - row) * width;
            System.arraycopy(rgb, 3 * from, rgb, 0, 3 * keep);
            System.arraycopy(normal, normalChannels * from, normal, 0, normalChannels * keep);
            start = row;
        }
    }

    /**
     * One tile's two horizon maps shrunk by a factor as its rows arrive: what TextureFit.shrink makes of the tile's crop
     * (each channel of each block summed, then rounded to the nearest over its texel count), without the crop.
     */
    static final class Horizons {
        private final WebPyramid.Tile tile;
        private final int f, outWidth;
        private final int[] low, high;
        /** Per block of the block row being summed: 4 channel sums of the low word, then 4 of the high. */
        private final long[] sums;
        private int rowsInBlock, blockRow;

        Horizons(WebPyramid.Tile tile, int f) {
            this.tile = tile;
            this.f = f;
            int cw = tile.x1() - tile.x0(), ch = tile.y1() - tile.y0();
            outWidth = (cw + f - 1) / f;
            int outHeight = (ch + f - 1) / f;
            low = new int[outWidth * outHeight];
            high = new int[outWidth * outHeight];
            sums = new long[8 * outWidth];
        }

        /** Adds the level's row {@code y}, its words at {@code lowWords[from ..]}, {@code highWords[from ..]} from the level's left edge. */
        void add(int y, int[] lowWords, int[] highWords, int from) {
            for (int x = tile.x0(); x < tile.x1(); x++) {
                int s = 8 * ((x - tile.x0()) / f), p = lowWords[from + x], q = highWords[from + x];
                sums[s] += p >>> 24; sums[s + 1] += p >> 16 & 0xff; sums[s + 2] += p >> 8 & 0xff; sums[s + 3] += p & 0xff;
                sums[s + 4] += q >>> 24; sums[s + 5] += q >> 16 & 0xff; sums[s + 6] += q >> 8 & 0xff; sums[s + 7] += q & 0xff;
            }
            rowsInBlock++;
            if (rowsInBlock == f || y == tile.y1() - 1) {
                int cw = tile.x1() - tile.x0();
                for (int bx = 0; bx < outWidth; bx++) {
                    long n = (long) Math.min(f, cw - bx * f) * rowsInBlock;
                    int s = 8 * bx, o = blockRow * outWidth + bx;
                    low[o] = word(sums, s, n);
                    high[o] = word(sums, s + 4, n);
                }
                Arrays.fill(sums, 0);
                rowsInBlock = 0;
                blockRow++;
            }
        }

        /** As TextureFit.shrink rounds a block: alpha, red, green, blue sums over {@code n} texels. */
        private static int word(long[] sums, int s, long n) {
            return (int) ((sums[s] + n / 2) / n) << 24 | (int) ((sums[s + 1] + n / 2) / n) << 16 | (int) ((sums[s + 2] + n / 2) / n) << 8
                    | (int) ((sums[s + 3] + n / 2) / n);
        }

        RgbaImage low() { return shrunk(low); }
        RgbaImage high() { return shrunk(high); }

        private RgbaImage shrunk(int[] words) {
            if (blockRow != words.length / outWidth) throw new IllegalStateException("tile " + tile.id() + " has " + blockRow + " of its block rows");
            return new RgbaImage(outWidth, words.length / outWidth, words);
        }
    }
}
