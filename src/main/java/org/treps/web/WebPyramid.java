package org.treps.web;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import org.treps.io.Json;

/**
 * How a canvas longer than {@link WebScene#PREVIEW_ABOVE} texels goes to the page: an overview (the whole canvas
 * shrunk by a power of two to at most {@link WebScene#PREVIEW_SIDE} a side, in preview.js, drawn first) and levels
 * of detail at factors 1, 2, 4, ... down to it, each cut into tiles of at most {@link #TILE_SIDE} texels a side,
 * one script each. The page fetches only the tiles of the coarsest level that still gives a texel a pixel, and only
 * those in view, so a 16k x 16k painting opens from its 512 overview and never needs more than a few tiles' textures.
 * Only the layout lives here (no pixels), so it is tested at any size.
 */
final class WebPyramid {
    /**
     * A tile's textures, margins included, are at most this long a side: a quarter of SwiftShader's 8192 in each
     * direction, so a view needs few of them (about 32 MB of textures a tile) and a phone can hold a handful.
     */
    static final int TILE_SIDE = 2048;

    /**
     * Texels each tile's textures reach beyond the part of the canvas it draws, so that the taps around a texel
     * (varnish blur, unsharp mask, the parallax march) read the neighbour tile's texels rather than a clamped edge.
     */
    static final int TILE_MARGIN = 32;

    private WebPyramid() {}

    /** One tile of a level: its texture's extent in the level's texels [x0, x1) x [y0, y1), margin included, and the part it draws. */
    record Tile(String id, int x0, int y0, int x1, int y1, int[] inner) {
        /** The script that holds its maps, relative to the page. */
        String script() { return "tiles/" + id + ".js"; }

        Map<String, Object> json() {
            return Json.object("id", id, "src", script(), "x", x0, "y", y0, "width", x1 - x0, "height", y1 - y0,
                    "inner", List.of(inner[0], inner[1], inner[2], inner[3]));
        }
    }

    /** A level of detail: the canvas shrunk by {@code factor} to {@code width x height} texels, and its tiles, row by row. */
    record Level(int factor, int width, int height, List<Tile> tiles) {}

    /** Whether a {@code w x h} canvas goes as an overview and tiles (else as one set of maps in maps.js). */
    static boolean applies(int w, int h) {
        return Math.max(w, h) > WebScene.PREVIEW_ABOVE;
    }

    /** The power of two the overview shrinks the canvas by: the least that brings the longest side within {@link WebScene#PREVIEW_SIDE}. */
    static int overviewFactor(int w, int h) {
        int f = 1;
        while (ceil(Math.max(w, h), f) > WebScene.PREVIEW_SIDE) f *= 2;
        return f;
    }

    /** The levels of detail, finest (factor 1) first, every power of two below the overview's factor. */
    static List<Level> levels(int w, int h) {
        List<Level> levels = new ArrayList<>();
        for (int f = 1; f < overviewFactor(w, h); f *= 2) {
            int lw = ceil(w, f), lh = ceil(h, f);
            int[] xs = cuts(lw), ys = cuts(lh);
            List<Tile> tiles = new ArrayList<>();
            for (int ty = 0; ty + 1 < ys.length; ty++)
                for (int tx = 0; tx + 1 < xs.length; tx++) {
                    int x0 = Math.max(0, xs[tx] - TILE_MARGIN), x1 = Math.min(lw, xs[tx + 1] + TILE_MARGIN);
                    int y0 = Math.max(0, ys[ty] - TILE_MARGIN), y1 = Math.min(lh, ys[ty + 1] + TILE_MARGIN);
                    tiles.add(new Tile("f" + f + "-" + ty + "-" + tx, x0, y0, x1, y1, new int[] {xs[tx], ys[ty], xs[tx + 1], ys[ty + 1]}));
                }
            levels.add(new Level(f, lw, lh, tiles));
        }
        return levels;
    }

    /** How many tiles a side of {@code n} texels splits into, so each with its margins fits {@link #TILE_SIDE}. */
    static int tileCount(int n) {
        return n <= TILE_SIDE ? 1 : (n + TILE_SIDE - 2 * TILE_MARGIN - 1) / (TILE_SIDE - 2 * TILE_MARGIN);
    }

    /** The tiles' inner boundaries along a side of {@code n} texels: 0, ..., n, as even as whole texels allow. */
    static int[] cuts(int n) {
        int k = tileCount(n);
        int[] c = new int[k + 1];
        for (int i = 0; i <= k; i++) c[i] = (int) Math.round((double) i * n / k);
        return c;
    }

    /** A side of {@code n} texels shrunk by {@code f}, partial blocks kept (as render.TextureFit shrinks). */
    static int ceil(int n, int f) {
        return (n + f - 1) / f;
    }
}
