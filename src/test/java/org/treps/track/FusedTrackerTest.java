package org.treps.track;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.function.Supplier;
import org.junit.jupiter.api.Test;
import org.treps.model.CameraRig;

/** A thread per camera: one camera failing mid-run does not stop the other, and is re-opened until a frame comes. */
class FusedTrackerTest {
    /** A real replay that fails like an unplugged camera after {@code failAfter} frames (never when negative). */
    private static final class Unplugged implements FrameSource {
        final FrameSource inner;
        final int failAfter;
        int n;

        Unplugged(FrameSource inner, int failAfter) {
            this.inner = inner;
            this.failAfter = failAfter;
        }

        @Override public Frame next() {
            if (failAfter >= 0 && n++ >= failAfter) throw new CameraUnavailableException("Camera 1 stopped delivering frames");
            return inner.next();
        }

        @Override public String description() { return "unplugged " + inner.description(); }

        @Override public void close() { inner.close(); }
    }

    @Test void aCameraThatFailsMidRunIsReopenedAndTheOtherGoesOn() throws Exception {
        MulticamReplay r = new MulticamReplay();
        CameraRig rig = new CameraRig(List.of(r.rig.get(0), r.rig.get(2)));
        AtomicInteger opens = new AtomicInteger();
        Supplier<FrameSource> centre = () -> new ImageSequenceSource(r.folder.resolve("cam0"), 30, false);
        // the first re-open fails on its first frame, as a looped replay whose folder is still away does
        Supplier<FrameSource> right = () -> {
            int n = opens.incrementAndGet();
            return new Unplugged(new ImageSequenceSource(r.folder.resolve("cam2"), 30, false), n == 1 ? 5 : n == 2 ? 0 : -1);
        };
        List<String> status = new CopyOnWriteArrayList<>();
        List<FusedEvent> events = new CopyOnWriteArrayList<>();
        CountDownLatch done = new CountDownLatch(1);
        try (FusedTracker t = new FusedTracker(List.of(centre, right), rig, r.settings)) {
            t.addStatusListener(status::add);
            t.addListener(events::add);
            t.addStopListener(reason -> done.countDown());
            t.start();
            assertThat(done.await(120, TimeUnit.SECONDS)).as("both replays ended").isTrue();
        }
        assertThat(opens.get()).isEqualTo(3);
        assertThat(status.get(0)).contains("camera 1: Camera 1 stopped delivering frames").contains("the other cameras go on").doesNotContain("\n");
        // back once, when a frame came, not when the re-open that failed began
        assertThat(status).hasSize(3).endsWith("camera 1 is back");
        assertThat(status.get(1)).startsWith("camera 1: Camera 1 stopped delivering frames");
        // every frame of the centre camera and of the right one's two runs made an event
        assertThat(events).hasSize(210 + 5 + 210);
    }
}
