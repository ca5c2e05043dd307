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

/**
 * The textures the page uploads, byte for byte those the desktop hosts upload (render.NormalTexture, the normals
 * with the height in alpha, the two horizon textures), as PNG data URLs inside a script: a page opened from
 * {@code file://} may neither fetch a file nor give WebGL an image from one (each file is an origin of its own), but
 * it may run a script beside it. The page decodes them with premultiplication and colour conversion off, so every
 * byte arrives as written.
 */
final class WebMaps {
    private WebMaps() {}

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
            maps.put("horizonLow", png(w, h, 4, rgba(relief.horizons().lowAzimuths())));
            maps.put("horizonHigh", png(w, h, 4, rgba(relief.horizons().highAzimuths())));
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
