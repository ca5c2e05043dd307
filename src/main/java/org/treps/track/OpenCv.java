package org.treps.track;

/** Loads OpenCV's native library once per JVM; every class here that touches a Mat calls {@link #load()} first. */
public final class OpenCv {
    private static boolean loaded;

    private OpenCv() {}

    public static synchronized void load() {
        if (loaded) return;
        nu.pattern.OpenCV.loadLocally();
        loaded = true;
    }
}
