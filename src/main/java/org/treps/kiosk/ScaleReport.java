package org.treps.kiosk;

import java.util.Locale;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.TimeUnit;
import org.treps.render.viewer.ScaledScreen;

/**
 * Logs, once, what the render scale has settled at and what it costs in quality: after {@code seconds}, the scale of
 * the moment and the SSIM of such a frame against a full-size one of the same view ({@link ScaledScreen#quality()}).
 * For a site's calibration and for the frame-rate benchmark (docs/performance.md); off unless asked for, since the
 * check draws a full-size frame among the reduced ones.
 */
final class ScaleReport {
    private ScaleReport() {}

    static void after(ScaledScreen screen, double seconds, KioskLog log) {
        // the common pool's threads are daemons: a kiosk that ends before then is not held up by the wait
        CompletableFuture.delayedExecutor((long) (seconds * 1000), TimeUnit.MILLISECONDS).execute(() ->
                screen.quality().whenComplete((q, failure) -> {
                    if (failure != null) log.info("render scale: the quality check failed: " + failure.getMessage());
                    else log.info(String.format(Locale.ROOT, "render scale %.2f (%s, %d frames shown): SSIM %.4f against a full-size frame",
                            q.scale(), screen.automatic() ? "auto" : "fixed", screen.framesShown(), q.ssim()));
                }));
    }
}
