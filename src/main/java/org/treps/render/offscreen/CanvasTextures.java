package org.treps.render.offscreen;

import static org.lwjgl.opengl.GL11.*;

import java.nio.ByteBuffer;
import org.lwjgl.system.MemoryUtil;
import org.treps.model.NormalMap;
import org.treps.model.RgbaImage;
import org.treps.render.NormalTexture;
import org.treps.render.ReliefMaps;

/**
 * The colour and normal textures of one canvas in an {@link OffscreenRenderer}'s context, and with a relief the
 * normals-with-height and the two horizon textures. Close to free them.
 */
public final class CanvasTextures implements AutoCloseable {
    private final OffscreenRenderer owner;
    private final NormalMap normals;
    final int width, height;
    final int colour;
    private int normal;
    private double normalBump;
    private boolean closed;
    /** The relief as uploaded (shrunk like the other textures), or null; its textures are 0 without one. */
    final ReliefMaps relief;
    final int normalWithHeight, horizonLow, horizonHigh;

    CanvasTextures(OffscreenRenderer owner, RgbaImage colourImage, NormalMap normals, ReliefMaps relief) {
        this.owner = owner;
        this.normals = normals;
        this.width = colourImage.width();
        this.height = colourImage.height();
        this.colour = upload(colourBytes(colourImage), GL_RGBA, width, height);
        this.normal = upload(NormalTexture.encode(normals, 1.0), GL_RGB, width, height);
        this.normalBump = 1.0;
        this.relief = relief;
        if (relief != null) {
            normalWithHeight = upload(relief.normalsWithHeight(normals), GL_RGBA, width, height);
            horizonLow = upload(colourBytes(new RgbaImage(width, height, relief.horizons().lowAzimuths())), GL_RGBA, width, height);
            horizonHigh = upload(colourBytes(new RgbaImage(width, height, relief.horizons().highAzimuths())), GL_RGBA, width, height);
        } else {
            normalWithHeight = horizonLow = horizonHigh = 0;
        }
    }

    /** The texture side the shader path samples; its bump strength is a uniform, so the texture stays as stored. */
    int normalTexture() { return normalFor(1.0); }

    /** The fixed-function Gouraud path cannot scale normals itself, so it gets a texture re-encoded with {@code bump}. */
    int normalFor(double bump) {
        if (bump != normalBump) {
            glDeleteTextures(normal);
            normal = upload(NormalTexture.encode(normals, bump), GL_RGB, width, height);
            normalBump = bump;
        }
        return normal;
    }

    OffscreenRenderer owner() { return owner; }

    private static byte[] colourBytes(RgbaImage image) {
        int[] px = image.pixels();
        byte[] rgba = new byte[px.length * 4];
        for (int i = 0; i < px.length; i++) {
            int p = px[i];
            rgba[4 * i] = (byte) (p >> 16);
            rgba[4 * i + 1] = (byte) (p >> 8);
            rgba[4 * i + 2] = (byte) p;
            rgba[4 * i + 3] = (byte) (p >>> 24);
        }
        return rgba;
    }

    /** Rows go up top row first, so texture t = 0 is the painting's top edge (docs/rendering.md). */
    private static int upload(byte[] bytes, int format, int w, int h) {
        ByteBuffer buffer = MemoryUtil.memAlloc(bytes.length);
        try {
            buffer.put(bytes).flip();
            int id = glGenTextures();
            glBindTexture(GL_TEXTURE_2D, id);
            glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, org.lwjgl.opengl.GL12.GL_CLAMP_TO_EDGE);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, org.lwjgl.opengl.GL12.GL_CLAMP_TO_EDGE);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
            glTexImage2D(GL_TEXTURE_2D, 0, format == GL_RGBA ? GL_RGBA8 : GL_RGB8, w, h, 0, format, GL_UNSIGNED_BYTE, buffer);
            // a 4096 texture drawn at 1920 wide reads every other texel from all over memory; mipmaps keep it local
            org.lwjgl.opengl.GL30.glGenerateMipmap(GL_TEXTURE_2D);
            return id;
        } finally {
            MemoryUtil.memFree(buffer);
        }
    }

    boolean closed() { return closed; }

    @Override public void close() {
        if (closed) return;
        closed = true;
        owner.makeCurrent();
        glDeleteTextures(colour);
        glDeleteTextures(normal);
        if (relief != null) {
            glDeleteTextures(normalWithHeight);
            glDeleteTextures(horizonLow);
            glDeleteTextures(horizonHigh);
        }
    }
}
