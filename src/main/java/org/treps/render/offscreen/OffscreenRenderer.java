package org.treps.render.offscreen;

import static org.lwjgl.opengl.GL11.*;
import static org.lwjgl.opengl.GL13.*;
import static org.lwjgl.opengl.GL20.*;
import static org.lwjgl.opengl.GL30.*;

import java.nio.ByteBuffer;
import java.util.HashMap;
import java.util.Map;
import java.util.function.Consumer;
import org.lwjgl.system.MemoryUtil;
import org.treps.model.NormalMap;
import org.treps.model.RgbaImage;
import org.treps.render.CanvasSpace;
import org.treps.render.GouraudLightMap;
import org.treps.render.Lighting;
import org.treps.render.Relief;
import org.treps.render.ReliefMaps;
import org.treps.render.Shading;
import org.treps.render.ShaderSource;
import org.treps.render.ShaderVariant;
import org.treps.render.TextureFit;
import org.treps.render.Uniforms;

/**
 * Draws the canvas quad with the shared shader set into a framebuffer object through OSMesa and reads it
 * back: no X server, no GPU. Not thread-safe; use it on the thread that opened it, and close it.
 * <pre>
 * try (OffscreenRenderer r = OffscreenRenderer.open(); CanvasTextures t = r.upload(colour, normals, notices::add)) {
 *     RgbaImage lit = r.render(t, Shading.PHONG, lighting, 1920, 1080);
 * }
 * </pre>
 */
public final class OffscreenRenderer implements AutoCloseable {
    private final OsMesaContext context;
    private final int maxTextureSize;
    private final int textureLimit;
    /** Compiled programs by variant: a frame compiles in only what it uses (mode, relief, coat; see ShaderVariant). */
    private final Map<ShaderVariant, ShaderProgram> programs = new HashMap<>();
    private int framebuffer, renderbuffer, fbWidth, fbHeight;

    private OffscreenRenderer(OsMesaContext context, int textureLimit) {
        this.context = context;
        this.maxTextureSize = glGetInteger(GL_MAX_TEXTURE_SIZE);
        this.textureLimit = Math.min(maxTextureSize, textureLimit);
    }

    /** Opens an OSMesa context on the calling thread. */
    public static OffscreenRenderer open() { return open(Integer.MAX_VALUE); }

    /** As {@link #open()}, treating textures longer than {@code textureLimit} as too large (tests use it to force shrinking). */
    public static OffscreenRenderer open(int textureLimit) {
        OsMesaContext context = OsMesaContext.open();
        try {
            return new OffscreenRenderer(context, textureLimit);
        } catch (RuntimeException e) {
            context.close();
            throw e;
        }
    }

    /** GL_MAX_TEXTURE_SIZE of this context. */
    public int maxTextureSize() { return maxTextureSize; }

    /** The GL version and renderer strings, for reports. */
    public String describe() { return glGetString(GL_VERSION) + ", " + glGetString(GL_RENDERER); }

    /**
     * Uploads {@code colour} and {@code normals} (not modified, same size). Larger than the texture limit, both are
     * shrunk by a whole factor first and {@code notices} hears about it once.
     */
    public CanvasTextures upload(RgbaImage colour, NormalMap normals, Consumer<String> notices) {
        return upload(colour, normals, null, notices);
    }

    /**
     * As above with the height field: {@code relief} (may be null; same size) supplies the shadows, occlusion and
     * parallax a {@link Relief} asks for, and is shrunk with the rest when it must be.
     */
    public CanvasTextures upload(RgbaImage colour, NormalMap normals, ReliefMaps relief, Consumer<String> notices) {
        if (relief != null && !relief.heights().sameSize(colour.width(), colour.height()))
            throw new IllegalArgumentException("colour is " + colour.width() + "x" + colour.height()
                    + " but heights are " + relief.heights().width() + "x" + relief.heights().height());
        if (!normals.sameSize(colour.width(), colour.height()))
            throw new IllegalArgumentException("colour is " + colour.width() + "x" + colour.height()
                    + " but normals are " + normals.width() + "x" + normals.height());
        makeCurrent();
        int f = TextureFit.factor(colour.width(), colour.height(), textureLimit);
        if (f > 1) {
            colour = TextureFit.shrink(colour, f);
            normals = TextureFit.shrink(normals, f);
            if (relief != null) relief = relief.shrink(f);
            notices.accept("textures of " + Math.max(colour.width() * f, colour.height()) + " pixels exceed this GL's limit of "
                    + textureLimit + "; shrunk by " + f + " to " + colour.width() + "x" + colour.height());
        }
        return new CanvasTextures(this, colour, normals, relief);
    }

    /** Draws and reads back one frame of {@code width x height}. */
    public RgbaImage render(CanvasTextures textures, Shading shading, Lighting lighting, int width, int height) {
        return render(textures, shading, lighting, Relief.NONE, width, height);
    }

    /** Draws and reads back one frame with the shadows, occlusion and parallax of {@code relief}. */
    public RgbaImage render(CanvasTextures textures, Shading shading, Lighting lighting, Relief relief, int width, int height) {
        draw(textures, shading, lighting, relief, width, height);
        return read();
    }

    /** Draws one frame and waits for it to finish (the benchmark's unit of work). */
    public void draw(CanvasTextures textures, Shading shading, Lighting lighting, int width, int height) {
        draw(textures, shading, lighting, Relief.NONE, width, height);
    }

    /**
     * As above with {@code relief}; it needs textures uploaded with a height field. The seed's Gouraud combiners and
     * the flat model have no relief terms and ignore it.
     */
    public void draw(CanvasTextures textures, Shading shading, Lighting lighting, Relief relief, int width, int height) {
        if (textures.owner() != this || textures.closed()) throw new IllegalArgumentException("textures belong to another or a closed renderer");
        boolean withRelief = relief.usesHeight() && shading.usesShader() && shading != Shading.FLAT;
        if (withRelief && textures.relief == null)
            throw new IllegalArgumentException("shadows, occlusion and parallax need textures uploaded with a height map");
        makeCurrent();
        bindFramebuffer(width, height);
        glViewport(0, 0, width, height);
        glClearColor(0, 0, 0, 1);
        glClear(GL_COLOR_BUFFER_BIT);
        // at the texture's own size every pixel centre sits on a texel centre: sample it exactly
        int filter = width == textures.width && height == textures.height ? GL_NEAREST : GL_LINEAR;
        CanvasSpace space = CanvasSpace.of(textures.width, textures.height);
        if (shading.usesShader()) {
            Relief drawn = withRelief ? relief : Relief.NONE;
            ShaderVariant variant = ShaderVariant.of(shading, lighting, drawn);
            ShaderProgram program = programs.computeIfAbsent(variant,
                    v -> ShaderProgram.compile(shading, ShaderSource.vertex(), v.fragmentSource()));
            glUseProgram(program.id());
            program.set(Uniforms.of(variant, lighting, space, drawn, textures.relief));
            bind(Uniforms.COLOUR_UNIT, textures.colour, filter);
            bind(Uniforms.NORMAL_UNIT, variant.usesHeight() ? textures.normalWithHeight : textures.normalTexture(), filter);
            if (variant.usesHorizons()) {
                // magnified, horizons are bilinear so shadow edges do not step at texel borders; minified (a texel
                // under a pixel) the nearest texel of the nearest mipmap costs a quarter of the reads
                bindHorizon(Uniforms.HORIZON_LOW_UNIT, textures.horizonLow);
                bindHorizon(Uniforms.HORIZON_HIGH_UNIT, textures.horizonHigh);
            }
            quad(1);
            glUseProgram(0);
        } else {
            Dot3Combiners.setUp(textures.normalFor(lighting.bumpStrength()), textures.colour,
                    GouraudLightMap.colour(lighting, space), lighting.light().rgb(), filter);
            quad(Dot3Combiners.UNITS);
            Dot3Combiners.tearDown();
        }
        glFinish();
        int error = glGetError();
        if (error != GL_NO_ERROR) throw new IllegalStateException("GL error 0x" + Integer.toHexString(error) + " drawing " + shading);
    }

    /** Reads the last frame, top row first. */
    public RgbaImage read() {
        makeCurrent();
        ByteBuffer buffer = MemoryUtil.memAlloc(fbWidth * fbHeight * 4);
        try {
            glPixelStorei(GL_PACK_ALIGNMENT, 1);
            glReadPixels(0, 0, fbWidth, fbHeight, GL_RGBA, GL_UNSIGNED_BYTE, buffer);
            int[] argb = new int[fbWidth * fbHeight];
            for (int y = 0; y < fbHeight; y++) {
                int row = (fbHeight - 1 - y) * fbWidth * 4;   // GL rows run bottom-up
                for (int x = 0; x < fbWidth; x++) {
                    int i = row + 4 * x;
                    argb[y * fbWidth + x] = 0xff000000 | (buffer.get(i) & 0xff) << 16 | (buffer.get(i + 1) & 0xff) << 8 | buffer.get(i + 2) & 0xff;
                }
            }
            return new RgbaImage(fbWidth, fbHeight, argb);
        } finally {
            MemoryUtil.memFree(buffer);
        }
    }

    private static void bind(int unit, int texture, int filter) {
        glActiveTexture(GL_TEXTURE0 + unit);
        glBindTexture(GL_TEXTURE_2D, texture);
        filter(filter);
    }

    private static void bindHorizon(int unit, int texture) {
        glActiveTexture(GL_TEXTURE0 + unit);
        glBindTexture(GL_TEXTURE_2D, texture);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    }

    /** {@code GL_NEAREST} for exact texel reads, else bilinear from the nearest mipmap level (trilinear costs twice the texture reads). */
    static void filter(int filter) {
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter == GL_NEAREST ? GL_NEAREST : GL_LINEAR_MIPMAP_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
    }

    /** The canvas filling the viewport; (0,0) texture coordinates at the top-left, on every unit in use. */
    private static void quad(int units) {
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        float[][] corners = {{-1, 1, 0, 0}, {-1, -1, 0, 1}, {1, -1, 1, 1}, {1, 1, 1, 0}};
        glBegin(GL_QUADS);
        for (float[] c : corners) {
            for (int u = 0; u < units; u++) glMultiTexCoord2f(GL_TEXTURE0 + u, c[2], c[3]);
            glVertex2f(c[0], c[1]);
        }
        glEnd();
    }

    private void bindFramebuffer(int width, int height) {
        if (framebuffer != 0 && fbWidth == width && fbHeight == height) {
            glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
            return;
        }
        deleteFramebuffer();
        framebuffer = glGenFramebuffers();
        renderbuffer = glGenRenderbuffers();
        glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
        glBindRenderbuffer(GL_RENDERBUFFER, renderbuffer);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, renderbuffer);
        int status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
        if (status != GL_FRAMEBUFFER_COMPLETE) throw new IllegalStateException("framebuffer " + width + "x" + height + " incomplete: 0x" + Integer.toHexString(status));
        fbWidth = width;
        fbHeight = height;
    }

    private void deleteFramebuffer() {
        if (framebuffer == 0) return;
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        glDeleteFramebuffers(framebuffer);
        glDeleteRenderbuffers(renderbuffer);
        framebuffer = 0;
    }

    void makeCurrent() { context.makeCurrent(); }

    @Override public void close() {
        context.makeCurrent();
        deleteFramebuffer();
        programs.values().forEach(ShaderProgram::delete);
        programs.clear();
        context.close();
    }
}
