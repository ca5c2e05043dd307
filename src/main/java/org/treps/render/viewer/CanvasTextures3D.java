package org.treps.render.viewer;

import java.awt.image.BufferedImage;
import org.jogamp.java3d.ImageComponent;
import org.jogamp.java3d.ImageComponent2D;
import org.jogamp.java3d.Texture;
import org.jogamp.java3d.Texture2D;
import org.treps.model.NormalMap;
import org.treps.model.RgbaImage;
import org.treps.render.NormalTexture;

/**
 * Java 3D textures holding the colour image and the 8-bit normal encoding. The images go in with yUp = true,
 * which puts image row 0 at t = 0 — the same layout the OSMesa host uploads, so the shaders see one convention.
 */
final class CanvasTextures3D {
    private CanvasTextures3D() {}

    static Texture2D colour(RgbaImage image) {
        BufferedImage b = new BufferedImage(image.width(), image.height(), BufferedImage.TYPE_INT_ARGB);
        b.setRGB(0, 0, image.width(), image.height(), image.pixels(), 0, image.width());
        return texture(new ImageComponent2D(ImageComponent.FORMAT_RGBA, b, false, true), Texture.RGBA);
    }

    static Texture2D normals(NormalMap normals, double bump) {
        int w = normals.width(), h = normals.height();
        BufferedImage b = new BufferedImage(w, h, BufferedImage.TYPE_INT_RGB);
        pack(normals, bump, b, 1);
        // by reference, so that a live build's next normals are written into this image in place (refillNormals)
        ImageComponent2D image = new ImageComponent2D(ImageComponent.FORMAT_RGB, b, true, true);
        image.setCapability(ImageComponent.ALLOW_IMAGE_READ);
        image.setCapability(ImageComponent.ALLOW_IMAGE_WRITE);
        Texture2D t = texture(image, Texture.RGB);
        t.setCapability(Texture.ALLOW_IMAGE_WRITE);
        t.setCapability(Texture.ALLOW_IMAGE_READ);
        return t;
    }

    /**
     * Writes {@code normals} into {@code t} (made by {@link #normals}, of the same size) in place: Java 3D uploads the
     * new pixels into the texture it has, where a new Texture2D is a new texture object, an image copy and a
     * scene-graph change. With {@code step} > 1 only every step-th normal of every step-th row is encoded and fills
     * its step x step block (a growing surface's glimpse; step 1 is exactly {@link #normals}'s texture). False when
     * {@code t} is not such a texture.
     */
    static boolean refillNormals(Texture2D t, NormalMap normals, double bump, int step) {
        if (t == null || !(t.getImage(0) instanceof ImageComponent2D image) || !image.isByReference()
                || !(image.getRenderedImage() instanceof BufferedImage b) || b.getType() != BufferedImage.TYPE_INT_RGB
                || b.getWidth() != normals.width() || b.getHeight() != normals.height()) return false;
        image.updateData((ic, x, y, w, h) -> pack(normals, bump, b, step), 0, 0, b.getWidth(), b.getHeight());
        return true;
    }

    /**
     * The encoding of {@link NormalTexture#packed} in float arithmetic with one reciprocal square root: several times
     * faster, and off by a level where a component lies within float rounding of a half-level. Used only for the
     * growing surface's reduced frames; the finished maps go in exactly.
     */
    private static int glimpse(float[] n, int i, float bump) {
        float x = n[i] * bump, y = n[i + 1] * bump, z = n[i + 2];
        float len2 = x * x + y * y + z * z;
        if (len2 == 0) { x = 0; y = 0; z = 1; len2 = 1; }
        float inv = (float) (1 / Math.sqrt(len2));
        return level(x * inv) << 16 | level(y * inv) << 8 | level(z * inv);
    }

    private static int level(float c) {
        return (int) ((Math.max(-1f, Math.min(1f, c)) + 1) * 127.5f + 0.5f);
    }

    /** The 8-bit normal encoding straight into {@code b}'s pixels (TYPE_INT_RGB, the normals' size), one in step x step. */
    private static void pack(NormalMap normals, double bump, BufferedImage b, int step) {
        float[] n = normals.data();
        int w = normals.width(), h = normals.height();
        int[] px = ((java.awt.image.DataBufferInt) b.getRaster().getDataBuffer()).getData();
        if (step == 1) {
            for (int i = 0; i < px.length; i++) px[i] = NormalTexture.packed(n, 3 * i, bump);
            return;
        }
        for (int y = 0; y < h; y += step) {
            int row = y * w;
            for (int x = 0; x < w; x += step) {
                int p = glimpse(n, 3 * (row + x), (float) bump);
                for (int xx = x, end = Math.min(x + step, w); xx < end; xx++) px[row + xx] = p;
            }
            for (int dy = 1, rows = Math.min(step, h - y); dy < rows; dy++) System.arraycopy(px, row, px, row + dy * w, w);
        }
    }

    /** The normal texture with the height in alpha, as the relief shaders read it (ReliefMaps#normalsWithHeight). */
    static Texture2D normalsWithHeight(org.treps.render.ReliefMaps relief, NormalMap normals) {
        byte[] rgba = relief.normalsWithHeight(normals);
        int w = normals.width(), h = normals.height();
        int[] px = new int[w * h];
        for (int i = 0; i < px.length; i++)
            px[i] = (rgba[4 * i + 3] & 0xff) << 24 | (rgba[4 * i] & 0xff) << 16 | (rgba[4 * i + 1] & 0xff) << 8 | rgba[4 * i + 2] & 0xff;
        return colour(new RgbaImage(w, h, px));
    }

    private static Texture2D texture(ImageComponent2D image, int format) {
        Texture2D t = new Texture2D(Texture.BASE_LEVEL, format, image.getWidth(), image.getHeight());
        t.setImage(0, image);
        t.setMinFilter(Texture.BASE_LEVEL_LINEAR);
        t.setMagFilter(Texture.BASE_LEVEL_LINEAR);
        t.setBoundaryModeS(Texture.CLAMP_TO_EDGE);
        t.setBoundaryModeT(Texture.CLAMP_TO_EDGE);
        return t;
    }
}
