package org.treps.render.offscreen;

import static org.lwjgl.glfw.GLFW.*;

import org.lwjgl.glfw.GLFWErrorCallback;
import org.lwjgl.opengl.GL;
import org.lwjgl.opengl.GLCapabilities;
import org.lwjgl.system.FunctionProvider;

/**
 * A GL context with no X server: GLFW's null platform with the OSMesa context API (Mesa llvmpipe on the CPU).
 * GLFW is initialised once for all open contexts and terminated when the last one closes, so many renders
 * in one JVM do not leak. Every method must be called on the thread that opened the context.
 */
final class OsMesaContext implements AutoCloseable {
    private static final Object LOCK = new Object();
    private static int open;

    private final long window;
    private final GLCapabilities capabilities;
    private boolean closed;

    private OsMesaContext(long window, GLCapabilities capabilities) {
        this.window = window;
        this.capabilities = capabilities;
    }

    static OsMesaContext open() {
        synchronized (LOCK) {
            if (open == 0) {
                glfwSetErrorCallback(null);
                glfwInitHint(GLFW_PLATFORM, GLFW_PLATFORM_NULL);
                if (!glfwInit()) throw new IllegalStateException("GLFW could not start its null platform for OSMesa");
            }
            glfwDefaultWindowHints();
            glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
            // no version or profile hints: OSMesa then gives its 4.5 compatibility context
            glfwWindowHint(GLFW_CONTEXT_CREATION_API, GLFW_OSMESA_CONTEXT_API);
            StringBuilder error = new StringBuilder();
            GLFWErrorCallback previous = glfwSetErrorCallback((code, description) ->
                    error.append(GLFWErrorCallback.getDescription(description)));
            long window = glfwCreateWindow(16, 16, "treps offscreen", 0, 0);
            glfwSetErrorCallback(previous);
            if (window == 0) {
                if (open == 0) glfwTerminate();
                throw new IllegalStateException("no OSMesa context (is libosmesa6 installed?): " + error);
            }
            glfwMakeContextCurrent(window);
            loadGlThroughGlfw();
            GLCapabilities caps = GL.createCapabilities();
            open++;
            return new OsMesaContext(window, caps);
        }
    }

    /**
     * LWJGL looks GL functions up in libGL (GLX) by default, which knows nothing of an OSMesa context;
     * resolving them through glfwGetProcAddress reaches OSMesaGetProcAddress instead.
     */
    private static void loadGlThroughGlfw() {
        FunctionProvider viaGlfw = new FunctionProvider() {
            @Override public long getFunctionAddress(java.nio.ByteBuffer name) { return glfwGetProcAddress(name); }
        };
        try {
            GL.create(viaGlfw);
        } catch (IllegalStateException alreadyLoaded) {
            GL.destroy();
            GL.create(viaGlfw);
        }
    }

    /** Makes this context current on the calling thread. */
    void makeCurrent() {
        if (closed) throw new IllegalStateException("the OSMesa context is closed");
        glfwMakeContextCurrent(window);
        GL.setCapabilities(capabilities);
    }

    GLCapabilities capabilities() { return capabilities; }

    @Override public void close() {
        synchronized (LOCK) {
            if (closed) return;
            closed = true;
            glfwMakeContextCurrent(0);
            GL.setCapabilities(null);
            glfwDestroyWindow(window);
            if (--open == 0) glfwTerminate();
        }
    }
}
