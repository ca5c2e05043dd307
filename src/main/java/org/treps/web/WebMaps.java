package org.treps.web;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.util.Base64;
import java.util.LinkedHashMap;
import java.util.Map;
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

    /**
     * The zlib level of a large canvas's tiles (the small canvas's maps and the overview take 9, the smallest): on a
     * 4096x4096 page 6 took 14 s for 15.7 MB of tiles where 9 took 127 s for 13.2 MB, which for a 16k painting is
     * minutes against half an hour (docs/performance.md, Web page).
     */
    static final int TILE_ZLIB_LEVEL = 6;

    /** The factor the horizon maps of a {@code w x h} canvas shrink by: 1 up to {@link #HORIZON_TEXELS} texels. */
    static int horizonFactor(int w, int h) {
        int f = 1;
        while ((long) ((w + f - 1) / f) * ((h + f - 1) / f) > HORIZON_TEXELS) f++;
        return f;
    }

    /** The maps of a canvas within {@link WebScene#PREVIEW_ABOVE} (or of an overview), as name to data URL: colour, normal with the height in alpha when there is a relief, horizonLow, horizonHigh. */
    static Map<String, Object> of(WebScene scene) {
        int w = scene.colour().width(), h = scene.colour().height();
        return new LinkedHashMap<>(Level.of(scene).maps(0, 0, w, h));
    }

    /**
     * A large canvas's overview: as {@link #of}, its horizons always rounded to {@link #HORIZON_LEVELS} (unless the
     * scene asks for full horizons): it is drawn only until the tiles come, and at 512 x 512 its exact horizons
     * would double the first script's weight (a 4096 x 4096 page's: 2.4 MB).
     */
    static Map<String, Object> overview(WebScene scene) {
        int w = scene.colour().width(), h = scene.colour().height();
        Level l = Level.of(scene);
        if (!scene.fullHorizons()) l = new Level(l.width, l.height, l.colour, l.normal, l.normalChannels, l.low, l.high, HORIZON_LEVELS, l.horizonFactor, true);
        return new LinkedHashMap<>(l.maps(0, 0, w, h));
    }

    /**
     * One level of detail's samples, as the desktop hosts upload them, made once so that each tile is a crop of them
     * (a 16k x 16k level's normals are a gigabyte: making them per tile would cost the tiles' count over again).
     */
    record Level(int width, int height, byte[] colour, byte[] normal, int normalChannels, int[] low, int[] high, int horizonLevels, int horizonFactor,
                 boolean smallest) {
        static Level of(WebScene scene) { return of(scene, true); }

        /** With {@code smallest} false the PNGs take {@link #TILE_ZLIB_LEVEL} (tiles). */

        static Level of(WebScene scene, boolean smallest) {
            RgbaImage c = scene.colour();
            int w = c.width(), h = c.height();
            ReliefMaps relief = scene.relief();
            int levels = scene.fullHorizons() ? 256 : WebMaps.horizonLevels(w, h), f = scene.fullHorizons() ? 1 : WebMaps.horizonFactor(w, h);
            if (relief == null) return new Level(w, h, rgb(c), NormalTexture.encode(scene.normals(), 1.0), 3, null, null, levels, f, smallest);
            return new Level(w, h, rgb(c), relief.normalsWithHeight(scene.normals()), 4, relief.horizons().lowAzimuths(),
                    relief.horizons().highAzimuths(), levels, f, smallest);
        }

        /** The maps of the level's texels [x0, x1) x [y0, y1), as name to data URL. */
        Map<String, String> maps(int x0, int y0, int x1, int y1) {
            if (low == null) return maps(x0, y0, x1, y1, null, null);
            return maps(x0, y0, x1, y1, TextureFit.shrink(crop(low, width, x0, y0, x1, y1), horizonFactor),
                    TextureFit.shrink(crop(high, width, x0, y0, x1, y1), horizonFactor));
        }

        /** As {@link #maps(int, int, int, int)} with the horizons of those texels already shrunk by {@link #horizonFactor} (null: no relief). */
        Map<String, String> maps(int x0, int y0, int x1, int y1, RgbaImage shrunkLow, RgbaImage shrunkHigh) {
            Map<String, String> maps = new LinkedHashMap<>();
            int cw = x1 - x0, ch = y1 - y0;
            maps.put("colour", png(cw, ch, 3, crop(colour, width, 3, x0, y0, x1, y1), smallest));
            maps.put("normal", png(cw, ch, normalChannels, crop(normal, width, normalChannels, x0, y0, x1, y1), smallest));
            if (shrunkLow != null) {
                maps.put("horizonLow", png(shrunkLow.width(), shrunkLow.height(), 4, quantised(rgba(shrunkLow.pixels()), horizonLevels), smallest));
                maps.put("horizonHigh", png(shrunkHigh.width(), shrunkHigh.height(), 4, quantised(rgba(shrunkHigh.pixels()), horizonLevels), smallest));
            }
            return maps;
        }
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

    static byte[] rgb(RgbaImage image) {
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

    private static String png(int w, int h, int channels, byte[] samples, boolean smallest) {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        try {
            PngEncoder.write(new PngEncoder.Pixels(w, h, channels, 1, samples), Map.of(), out, smallest ? 9 : TILE_ZLIB_LEVEL);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        return "data:image/png;base64," + Base64.getEncoder().encodeToString(out.toByteArray());
    }
}
