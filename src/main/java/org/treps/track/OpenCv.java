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

    /**
     * A TFLite network read from {@code file}, one reader at a time in the JVM: OpenCV 4.9's TFLite importer fills a
     * shared registry as it reads, and two cameras' threads reading their detectors' models at once crashed the JVM
     * there (SIGSEGV in std::_Rb_tree_insert_and_rebalance under Dnn.readNetFromTFLite, FusedEndToEndLatency).
     */
    static synchronized org.opencv.dnn.Net readTfLite(String file) {
        load();
        return org.opencv.dnn.Dnn.readNetFromTFLite(file);
    }
}
