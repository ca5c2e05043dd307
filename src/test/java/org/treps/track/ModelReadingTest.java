package org.treps.track;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CyclicBarrier;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;

/**
 * Several cameras' threads build their detectors at the same moment (FusedTracker starts them together). OpenCV 4.9's
 * TFLite importer is not safe for that: two reads at once crashed the JVM (SIGSEGV under Dnn.readNetFromTFLite), so
 * the models are read one at a time ({@link OpenCv#readTfLite}). Without that lock the race is not caught every time:
 * of four runs of this test without it, one failed (a thread could not build its detector), none crashed.
 */
class ModelReadingTest {
    @Test void detectorsBuiltOnSeveralThreadsAtOnceAreAllBuilt() throws Exception {
        int threads = 8, rounds = 20;
        ExecutorService pool = Executors.newFixedThreadPool(threads);
        CyclicBarrier together = new CyclicBarrier(threads);
        try {
            List<Future<Integer>> built = new ArrayList<>();
            for (int t = 0; t < threads; t++) {
                BlazeFaceDetector.Model model = t % 2 == 0 ? BlazeFaceDetector.Model.SHORT_RANGE : BlazeFaceDetector.Model.FULL_RANGE;
                built.add(pool.submit(() -> {
                    int n = 0;
                    for (int r = 0; r < rounds; r++) {
                        together.await(30, TimeUnit.SECONDS);
                        try (BlazeFaceDetector d = new BlazeFaceDetector(model); FacePresence p = t0(r) ? new FacePresence() : null) {
                            n++;
                        }
                    }
                    return n;
                }));
            }
            List<String> failures = new ArrayList<>();
            for (Future<Integer> f : built) {
                try {
                    assertThat(f.get(120, TimeUnit.SECONDS)).isEqualTo(rounds);
                } catch (java.util.concurrent.ExecutionException e) {
                    // a thread whose read failed breaks the barrier for the others: its own failure is the one to tell
                    if (!(e.getCause() instanceof java.util.concurrent.BrokenBarrierException)) failures.add(e.getCause().toString());
                    else failures.add("(waited for a thread that failed)");
                }
            }
            assertThat(failures).as("detectors that could not be built").isEmpty();
        } finally {
            pool.shutdownNow();
        }
    }

    /** Every other round also reads the face mesh (FacePresence), the other TFLite model the kiosk loads. */
    private static boolean t0(int round) { return round % 2 == 1; }
}
