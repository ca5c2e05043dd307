package org.treps.web;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.util.Base64;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.treps.io.Json;
import org.treps.io.PngEncoder;
import org.treps.model.RgbaImage;
import org.treps.render.NormalTexture;
import org.treps.render.ReliefMaps;
import org.treps.render.TextureFit;

/**
 * The textures the page uploads, byte for byte those the desktop hosts upload (render.NormalTexture, the normals
 * with the height in alpha, the two horizon textures), as PNG data URLs inside a script: a page opened from
 * {@code file://} may neither fetch a file nor give WebGL an image from one (each file is an origin of its own), but
 * it may run a script beside it. The page decodes them with premultiplication and colour conversion off, so every
 * byte arrives as written.
 */
final class WebMaps {
    /**
     * The horizon maps (8 bytes a texel that deflate hardly shrinks: 2.5 MB each for the 1024x768 sample) go at full
     * size up to this many texels, else shrunk by a whole factor to fit it. The shaders sample them by texture
     * coordinate, so any size serves; the shadows' edges soften by the factor. Above the sample's 786,432 texels.
     */
    static final int HORIZON_TEXELS = 1 << 20;

    /**
     * Up to this many texels the horizon maps go as the desktop's, 8 bits (the page is light anyway); above it each
     * horizon byte (the square root of the horizon's elevation sine) is rounded to {@link #HORIZON_LEVELS} levels.
     */
    static final int EXACT_HORIZON_TEXELS = 1 << 18;

    /**
     * 16 levels (0, 17, ..., 255) deflate the sample's two maps to 2.2 MB instead of 4.9 MB, and its page then differs
     * from OSMesa by 0.38 levels on average, 1.4 % of pixels more than 8 apart, under a low light (0.44 and 1.6 % in
     * raking mode), where halving the maps instead cost 2.09 levels and 5.3 % (docs/web.md, Limits). Rounding keeps 0
     * (open sky) and 255 exact, so no shader changes. On the 96x72 blobs of WebPageReliefTest, two lights with a wide
     * light came to 2.01 % at 16 levels (1.5 % at 8 bits): one reason small canvases keep their 8 bits.
     */
    static final int HORIZON_LEVELS = 16;

    /** The levels a {@code w x h} canvas's horizon bytes are rounded to: 256 (unchanged) up to {@link #EXACT_HORIZON_TEXELS}. */
    static int horizonLevels(int w, int h) {
        return (long) w * h <= EXACT_HORIZON_TEXELS ? 256 : HORIZON_LEVELS;
    }

    private WebMaps() {}

    /** The factor the horizon maps of a {@code w x h} canvas shrink by: 1 up to {@link #HORIZON_TEXELS} texels. */
    static int horizonFactor(int w, int h) {
        int f = 1;
        while ((long) ((w + f - 1) / f) * ((h + f - 1) / f) > HORIZON_TEXELS) f++;
        return f;
    }

    /**
     * Texels each tile's textures reach beyond the part of the canvas it draws, so that the taps around a texel
     * (varnish blur, unsharp mask, the parallax march) read the neighbour tile's texels rather than a clamped edge.
     */
    static final int TILE_MARGIN = 32;

    /**
     * The maps as the page reads them: for a canvas within {@link WebScene#MAX_SIDE}, name to data URL (colour, normal
     * with the height in alpha when there is a relief, horizonLow, horizonHigh); for a longer one, {@code tiles}: a list
     * of tiles of at most that side, each with its extent in canvas texels ({@code x, y, width, height}, margin
     * included), the part it draws ({@code inner}: x0, y0, x1, y1) and its own maps.
     */
    static Map<String, Object> of(WebScene scene) {
        int w = scene.colour().width(), h = scene.colour().height();
        int levels = scene.fullHorizons() ? 256 : horizonLevels(w, h), f = scene.fullHorizons() ? 1 : horizonFactor(w, h);
        if (Math.max(w, h) <= WebScene.MAX_SIDE) return new LinkedHashMap<>(maps(scene, 0, 0, w, h, levels, f));
        List<Object> tiles = new ArrayList<>();
        int[] xs = cuts(w), ys = cuts(h);
        for (int ty = 0; ty + 1 < ys.length; ty++)
            for (int tx = 0; tx + 1 < xs.length; tx++) {
                int x0 = Math.max(0, xs[tx] - TILE_MARGIN), x1 = Math.min(w, xs[tx + 1] + TILE_MARGIN);
                int y0 = Math.max(0, ys[ty] - TILE_MARGIN), y1 = Math.min(h, ys[ty + 1] + TILE_MARGIN);
                Map<String, Object> tile = Json.object("x", x0, "y", y0, "width", x1 - x0, "height", y1 - y0,
                        "inner", List.of(xs[tx], ys[ty], xs[tx + 1], ys[ty + 1]));
                tile.put("maps", maps(scene, x0, y0, x1, y1, levels, f));
                tiles.add(tile);
            }
        return Json.object("tiles", tiles);
    }

    /** How many tiles a side of {@code n} texels splits into, so each with its margins fits {@link WebScene#MAX_SIDE}. */
    static int tileCount(int n) {
        return n <= WebScene.MAX_SIDE ? 1 : (n + WebScene.MAX_SIDE - 2 * TILE_MARGIN - 1) / (WebScene.MAX_SIDE - 2 * TILE_MARGIN);
    }

    /** The tiles' inner boundaries along a side of {@code n} texels: 0, ..., n, as even as whole texels allow. */
    private static int[] cuts(int n) {
        int k = tileCount(n);
        int[] c = new int[k + 1];
        for (int i = 0; i <= k; i++) c[i] = (int) Math.round((double) i * n / k);
        return c;
    }

    /** The maps of the canvas's texels [x0, x1) x [y0, y1), as name to data URL. */
    private static Map<String, String> maps(WebScene scene, int x0, int y0, int x1, int y1, int levels, int f) {
        Map<String, String> maps = new LinkedHashMap<>();
        RgbaImage c = scene.colour();
        int w = c.width(), cw = x1 - x0, ch = y1 - y0;
        maps.put("colour", png(cw, ch, 3, crop(rgb(c), w, 3, x0, y0, x1, y1)));
        ReliefMaps relief = scene.relief();
        if (relief == null) {
            maps.put("normal", png(cw, ch, 3, crop(NormalTexture.encode(scene.normals(), 1.0), w, 3, x0, y0, x1, y1)));
        } else {
            maps.put("normal", png(cw, ch, 4, crop(relief.normalsWithHeight(scene.normals()), w, 4, x0, y0, x1, y1)));
            RgbaImage low = TextureFit.shrink(crop(relief.horizons().lowAzimuths(), w, x0, y0, x1, y1), f);
            RgbaImage high = TextureFit.shrink(crop(relief.horizons().highAzimuths(), w, x0, y0, x1, y1), f);
            maps.put("horizonLow", png(low.width(), low.height(), 4, quantised(rgba(low.pixels()), levels)));
            maps.put("horizonHigh", png(high.width(), high.height(), 4, quantised(rgba(high.pixels()), levels)));
        }
        return maps;
    }

    private static byte[] crop(byte[] samples, int w, int channels, int x0, int y0, int x1, int y1) {
        if (x0 == 0 && y0 == 0 && (long) x1 * y1 * channels == samples.length) return samples;
        int rowBytes = (x1 - x0) * channels;
        byte[] out = new byte[rowBytes * (y1 - y0)];
        for (int y = y0; y < y1; y++) System.arraycopy(samples, (y * w + x0) * channels, out, (y - y0) * rowBytes, rowBytes);
        return out;
    }

    private static RgbaImage crop(int[] argb, int w, int x0, int y0, int x1, int y1) {
        int cw = x1 - x0;
        int[] out = new int[cw * (y1 - y0)];
        for (int y = y0; y < y1; y++) System.arraycopy(argb, y * w + x0, out, (y - y0) * cw, cw);
        return new RgbaImage(cw, y1 - y0, out);
    }

    private static byte[] rgb(RgbaImage image) {
        int[] px = image.pixels();
        byte[] out = new byte[px.length * 3];
        for (int i = 0; i < px.length; i++) {
            out[3 * i] = (byte) (px[i] >> 16);
            out[3 * i + 1] = (byte) (px[i] >> 8);
            out[3 * i + 2] = (byte) px[i];
        }
        return out;
    }

    /** ARGB ints (the horizon map's packing, azimuth 0 in red) as RGBA bytes, as the OSMesa host uploads them. */
    private static byte[] rgba(int[] argb) {
        byte[] out = new byte[argb.length * 4];
        for (int i = 0; i < argb.length; i++) {
            int p = argb[i];
            out[4 * i] = (byte) (p >> 16);
            out[4 * i + 1] = (byte) (p >> 8);
            out[4 * i + 2] = (byte) p;
            out[4 * i + 3] = (byte) (p >>> 24);
        }
        return out;
    }

    /** Each byte rounded to the nearest of {@code levels} evenly spaced values from 0 to 255 (256: unchanged). */
    static byte[] quantised(byte[] bytes, int levels) {
        if (levels >= 256) return bytes;
        byte[] table = new byte[256];
        for (int v = 0; v < 256; v++)
            table[v] = (byte) Math.round(Math.round(v * (levels - 1) / 255.0) * 255.0 / (levels - 1));
        byte[] out = new byte[bytes.length];
        for (int i = 0; i < bytes.length; i++) out[i] = table[bytes[i] & 0xff];
        return out;
    }

    private static String png(int w, int h, int channels, byte[] samples) {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        try {
            PngEncoder.write(new PngEncoder.Pixels(w, h, channels, 1, samples), Map.of(), out, true);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        return "data:image/png;base64," + Base64.getEncoder().encodeToString(out.toByteArray());
    }
}
