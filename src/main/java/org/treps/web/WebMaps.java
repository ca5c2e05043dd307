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
     * size up to this many texels, else shrunk by a whole factor to fit it, so the sample's folder stays within 8 MB.
     * The shaders sample them by texture coordinate, so any size serves; the shadows' edges soften by the factor.
     */
    static final int HORIZON_TEXELS = 1 << 18;

    private WebMaps() {}

    /** The factor the horizon maps of a {@code w x h} canvas shrink by: 1 up to {@link #HORIZON_TEXELS} texels. */
    static int horizonFactor(int w, int h) {
        int f = 1;
        while ((long) ((w + f - 1) / f) * ((h + f - 1) / f) > HORIZON_TEXELS) f++;
        return f;
    }

    /** Name to data URL: colour, normal (with the height in alpha when there is a relief), horizonLow, horizonHigh. */
    static Map<String, String> of(WebScene scene) {
        Map<String, String> maps = new LinkedHashMap<>();
        RgbaImage c = scene.colour();
        int w = c.width(), h = c.height();
        maps.put("colour", png(w, h, 3, rgb(c)));
        ReliefMaps relief = scene.relief();
        if (relief == null) {
            maps.put("normal", png(w, h, 3, NormalTexture.encode(scene.normals(), 1.0)));
        } else {
            maps.put("normal", png(w, h, 4, relief.normalsWithHeight(scene.normals())));
            int f = scene.fullHorizons() ? 1 : horizonFactor(w, h);
            RgbaImage low = TextureFit.shrink(new RgbaImage(w, h, relief.horizons().lowAzimuths()), f);
            RgbaImage high = TextureFit.shrink(new RgbaImage(w, h, relief.horizons().highAzimuths()), f);
            maps.put("horizonLow", png(low.width(), low.height(), 4, rgba(low.pixels())));
            maps.put("horizonHigh", png(high.width(), high.height(), 4, rgba(high.pixels())));
        }
        return maps;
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

    private static String png(int w, int h, int channels, byte[] samples) {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        try {
            PngEncoder.write(new PngEncoder.Pixels(w, h, channels, 1, samples), Map.of(), out);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        return "data:image/png;base64," + Base64.getEncoder().encodeToString(out.toByteArray());
    }
}
