package org.treps.compose;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import org.junit.jupiter.api.Test;
import org.treps.model.HeightMap;

/**
 * The lit live view's source: the normals a build would make of each partial canvas; canvases offered while a frame
 * is in the works are dropped, except the two milestones (the first canvas, the first at half the strokes).
 */
class LiveNormalsTest {

    @Test void framesHoldTheNormalsTheChainMakesOfThePartialCanvas() {
        List<LiveNormals.Frame> frames = new CopyOnWriteArrayList<>();
        Surface built;
        try (LiveNormals live = new LiveNormals(SurfaceBuilderTest.STANDARD, frames::add, 0, 1.0)) {
            built = SurfaceBuilder.build(SyntheticPaintings.small(), SurfaceBuilderTest.STANDARD,
                    BuildOptions.defaults().withThreads(1).withLiveView(live, 10));
        }
        assertThat(frames).isNotEmpty();
        for (LiveNormals.Frame f : frames) {
            assertThat(f.normals()).isEqualTo(SurfaceBuilder.normalsOf(f.height(), SurfaceBuilderTest.STANDARD));
            assertThat(f.strokesDone() % 10).isZero();
        }
        // the build's own normals are those of its final height
        assertThat(SurfaceBuilder.normalsOf(built.heightMap(), SurfaceBuilderTest.STANDARD)).isEqualTo(built.normalMap());
    }

    @Test void aCanvasOfferedWhileAFrameIsInTheWorksIsDropped() throws Exception {
        java.util.concurrent.CountDownLatch entered = new java.util.concurrent.CountDownLatch(1), release = new java.util.concurrent.CountDownLatch(1);
        List<Long> seen = new CopyOnWriteArrayList<>();
        HeightMap h = new HeightMap(8, 8, new float[64]);
        try (LiveNormals live = new LiveNormals(SurfaceBuilderTest.STANDARD, f -> {
            seen.add(f.strokesDone());
            entered.countDown();
            try {
                release.await();
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
        }, 0, 1.0)) {
            live.update(h, 1, 10);
            entered.await();
            live.update(h, 2, 10);   // the first frame is still in the sink: dropped, not queued
            release.countDown();
        }
        assertThat(seen).containsExactly(1L);
    }

    /**
     * The count a live view promises whatever the machine's speed: the first canvas and the first at half the strokes
     * are lit even when they arrive in a burst (no time passes between the offers) while a frame is in the works,
     * and close() lights the one waiting before it returns; the canvases between are dropped.
     */
    @Test void theFirstAndTheHalfwayCanvasAreAlwaysLitAndTheRestFollowTheClock() throws Exception {
        java.util.concurrent.CountDownLatch entered = new java.util.concurrent.CountDownLatch(1), release = new java.util.concurrent.CountDownLatch(1);
        List<Long> seen = new CopyOnWriteArrayList<>();
        HeightMap h = new HeightMap(8, 8, new float[64]);
        try (LiveNormals live = new LiveNormals(SurfaceBuilderTest.STANDARD, f -> {
            seen.add(f.strokesDone());
            entered.countDown();
            try {
                release.await();
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
        }, LiveNormals.MIN_GAP_NANOS, LiveNormals.MAX_SHARE)) {
            for (long done = 300; done < 5200; done += 300) {
                live.update(h, done, 5200);
                if (done == 300) entered.await();   // the first is in the sink: every later offer meets a busy worker
            }
            release.countDown();
        }
        assertThat(seen).containsExactly(300L, 2700L);
    }

    /** An idle worker and no gap: every canvas is lit, milestones or not (the clock alone thins them). */
    @Test @org.junit.jupiter.api.Timeout(30) void withNoGapEveryCanvasOfferedToAnIdleWorkerIsLit() {
        List<Long> seen = new CopyOnWriteArrayList<>();
        try (LiveNormals live = new LiveNormals(SurfaceBuilderTest.STANDARD, f -> seen.add(f.strokesDone()), 0, 1.0)) {
            HeightMap h = new HeightMap(8, 8, new float[64]);
            for (long done = 1; done <= 4; done++) {
                live.update(h, done, 4);
                long expected = done;
                while (live.frames() < expected) Thread.onSpinWait();   // the worker's own count: the frame reached the sink
            }
        }
        assertThat(seen).containsExactly(1L, 2L, 3L, 4L);
    }
}
