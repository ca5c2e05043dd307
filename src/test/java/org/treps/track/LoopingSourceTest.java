package org.treps.track;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.opencv.core.Core;
import org.opencv.core.Mat;

/** {@code --replay PATH --loop}: the recording again and again, its clock and frame numbers running on. */
class LoopingSourceTest {
    @BeforeAll static void loadOpenCv() {
        OpenCv.load();
    }

    @Test void aLoopReplaysEveryFrameAgainWithTimeRunningOn() {
        Replay still = new Replay("still");   // 45 frames, no timestamps.csv
        int n = 45;
        double fps = 25;
        List<Long> stamps = new ArrayList<>();
        List<Integer> indices = new ArrayList<>();
        List<Mat> firstPass = new ArrayList<>();
        try (LoopingSource loop = new LoopingSource(() -> new ImageSequenceSource(still.folder, fps, false))) {
            for (int i = 0; i < 2 * n + 10; i++) {
                try (Frame f = loop.next()) {
                    assertThat(f).as("frame %d", i).isNotNull();
                    stamps.add(f.timestampNanos());
                    indices.add(f.index());
                    if (i < n) firstPass.add(f.image().clone());
                    else {
                        // the second and third passes show the same pictures as the first
                        Mat diff = new Mat();
                        Core.absdiff(f.image(), firstPass.get(i % n), diff);
                        assertThat(Core.countNonZero(diff.reshape(1))).as("frame %d against frame %d", i, i % n).isZero();
                        diff.release();
                    }
                }
            }
            assertThat(loop.passes()).isEqualTo(3);
        }
        firstPass.forEach(Mat::release);
        long step = Math.round(1e9 / fps);
        for (int i = 1; i < stamps.size(); i++) {
            // one frame interval apart everywhere, across the joins too: the smoother never sees time stand still
            assertThat(stamps.get(i) - stamps.get(i - 1)).as("interval before frame %d", i).isBetween(step - 1, step + 1);
            assertThat(indices.get(i)).isEqualTo(i);
        }
    }

    @Test void eachPassOpensAFreshSourceAndClosesTheOldOne() {
        Replay still = new Replay("still");
        List<FrameSource> opened = new ArrayList<>();
        int[] closed = {0};
        try (LoopingSource loop = new LoopingSource(() -> {
            ImageSequenceSource real = new ImageSequenceSource(still.folder, 30, false);
            FrameSource counted = new FrameSource() {
                @Override public Frame next() { return real.next(); }
                @Override public String description() { return real.description(); }
                @Override public void close() {
                    closed[0]++;
                    real.close();
                }
            };
            opened.add(counted);
            return counted;
        })) {
            for (int i = 0; i < 100; i++) loop.next().close();
            assertThat(opened).hasSize(3);
            assertThat(closed[0]).as("passes closed while playing").isEqualTo(2);
        }
        assertThat(closed[0]).as("and the last on close").isEqualTo(3);
    }
}
