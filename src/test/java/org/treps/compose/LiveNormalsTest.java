package org.treps.compose;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import org.junit.jupiter.api.Test;
import org.treps.model.HeightMap;

/** The lit live view's source: the normals a build would make of each partial canvas, dropped rather than queued. */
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
            live.update(h, 1, 3);
            entered.await();
            live.update(h, 2, 3);   // the first frame is still in the sink: dropped, not queued
            release.countDown();
        }
        assertThat(seen).containsExactly(1L);
    }
}
