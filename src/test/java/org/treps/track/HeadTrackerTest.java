package org.treps.track;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.treps.model.CameraSettings;
import org.treps.model.CameraSettings.Detector;

class HeadTrackerTest {

    @Test
    void publishesTheSameEventsAsTheProcessorFromOneNamedDaemonThread() throws Exception {
        Replay replay = new Replay("moving");
        CameraSettings settings = Replay.settings(Detector.LBP);
        List<TrackingEvent> direct = replay.run(settings).stream().map(Replay.Step::event).toList();

        HeadTracker tracker = new HeadTracker(() -> new ImageSequenceSource(replay.folder, replay.fps, false), settings);
        List<TrackingEvent> events = new CopyOnWriteArrayList<>();
        List<Thread> threads = new CopyOnWriteArrayList<>();
        CountDownLatch done = new CountDownLatch(1);
        tracker.addListener(e -> {
            events.add(e);
            threads.add(Thread.currentThread());
        });
        tracker.addStopListener(reason -> done.countDown());
        assertThat(tracker.latest().state()).isEqualTo(TrackState.CENTRED);
        tracker.start();
        assertThat(done.await(30, TimeUnit.SECONDS)).isTrue();
        assertThat(tracker.failure()).isNull();
        assertThat(tracker.isRunning()).isFalse();
        assertThat(events).hasSize(direct.size());
        for (int i = 0; i < direct.size(); i++) {
            TrackingEvent a = direct.get(i), b = events.get(i);
            assertThat(b.frameIndex()).isEqualTo(i);
            assertThat(b.eye()).isEqualTo(a.eye());
            assertThat(b.face()).isEqualTo(a.face());
            assertThat(b.viewerX()).isEqualTo(a.viewerX());
        }
        assertThat(threads).allSatisfy(t -> {
            assertThat(t.getName()).isEqualTo(HeadTracker.THREAD_NAME);
            assertThat(t.isDaemon()).isTrue();
        });
        assertThat(tracker.latest()).isSameAs(events.get(events.size() - 1));
    }

    @Test
    void stopsCleanlyMidRunAndHandsOutTheLastFrame() throws Exception {
        Replay replay = new Replay("still");
        HeadTracker tracker = new HeadTracker(() -> new ImageSequenceSource(replay.folder, 30, true), Replay.settings(Detector.HAAR));
        tracker.keepFrames(true);
        CountDownLatch some = new CountDownLatch(5);
        tracker.addListener(e -> some.countDown());
        tracker.start();
        long stopMillis;
        try {
            assertThat(some.await(20, TimeUnit.SECONDS)).isTrue();
            TrackedFrame frame = tracker.lastFrame();
            assertThat(tracker.fps()).isBetween(5.0, 60.0); // a replay paced at 30 fps, on a busy machine
            assertThat(frame).isNotNull();
            assertThat(frame.image().width()).isEqualTo(320);
            assertThat(frame.event().face()).isNotNull();
            assertThat(frame.eyeWindow()).isEqualTo(frame.event().face()); // scale factor 1: the window is the box
            // a grey frame comes back grey: r = g = b
            int argb = frame.image().argb(10, 10);
            assertThat((argb >> 16) & 0xFF).isEqualTo(argb & 0xFF);
        } finally {
            // stopped whatever failed above: a tracker left running would fail the thread checks of the next tests
            long start = System.nanoTime();
            tracker.stop();
            stopMillis = (System.nanoTime() - start) / 1_000_000;
        }
        assertThat(stopMillis).isLessThan(1000);
        assertThat(tracker.isRunning()).isFalse();
        assertThat(Thread.getAllStackTraces().keySet()).noneMatch(t -> t.getName().equals(HeadTracker.THREAD_NAME) && t.isAlive());
        tracker.stop(); // twice is fine
    }

    @Test
    void newSettingsApplyFromTheNextFrame() throws Exception {
        Replay replay = new Replay("still");
        CameraSettings plain = Replay.settings(Detector.HAAR);
        HeadTracker tracker = new HeadTracker(() -> new ImageSequenceSource(replay.folder, 30, true), plain);
        CountDownLatch mirroredSeen = new CountDownLatch(1);
        CountDownLatch first = new CountDownLatch(1);
        tracker.addListener(e -> {
            first.countDown();
            if (e.mirrored()) mirroredSeen.countDown();
        });
        tracker.start();
        assertThat(first.await(10, TimeUnit.SECONDS)).isTrue();
        tracker.settings(plain.withMirror(true));
        assertThat(mirroredSeen.await(10, TimeUnit.SECONDS)).isTrue();
        tracker.stop();
    }

    @Test
    void aCameraThatStopsMidSessionEndsTheThreadWithTheMessageAndKeepsTheLastPose() throws Exception {
        Replay replay = new Replay("still");
        // a real replay that then behaves like an unplugged camera
        class UnpluggedAfterTen implements FrameSource {
            final ImageSequenceSource frames = new ImageSequenceSource(replay.folder, 30, false);
            @Override public Frame next() {
                Frame f = frames.next();
                if (f.index() < 10) return f;
                f.close();
                throw CameraUnavailableException.stopped(0);
            }
            @Override public String description() { return "unplugged camera"; }
            @Override public void close() { frames.close(); }
        }
        HeadTracker tracker = new HeadTracker(UnpluggedAfterTen::new, Replay.settings(Detector.HAAR));
        CountDownLatch stopped = new CountDownLatch(1);
        tracker.addStopListener(reason -> stopped.countDown());
        tracker.start();
        assertThat(stopped.await(20, TimeUnit.SECONDS)).isTrue();
        assertThat(tracker.failure()).isEqualTo("Camera 0 stopped delivering frames; head tracking is off, the mouse moves the light");
        assertThat(tracker.latest().frameIndex()).isEqualTo(9);
        assertThat(tracker.isRunning()).isFalse();
    }

    @Test
    void startAndStopManyTimesLeavesNoThreadBehind() throws Exception {
        Replay replay = new Replay("still");
        HeadTracker tracker = new HeadTracker(() -> new ImageSequenceSource(replay.folder, 30, true), Replay.settings(Detector.LBP));
        int cycles = Boolean.getBoolean("treps.test.heavy") ? 100 : 8;
        for (int i = 0; i < cycles; i++) {
            CountDownLatch one = new CountDownLatch(1);
            java.util.function.Consumer<TrackingEvent> l = e -> one.countDown();
            tracker.addListener(l);
            tracker.start();
            tracker.start(); // a second start while running does nothing
            assertThat(one.await(10, TimeUnit.SECONDS)).isTrue();
            tracker.stop();
            tracker.removeListener(l);
            assertThat(tracker.isRunning()).isFalse();
        }
        // stop() joins the thread, so none may be left; no pause before looking (a 50 ms sleep stood here)
        assertThat(Thread.getAllStackTraces().keySet().stream().filter(t -> t.getName().equals(HeadTracker.THREAD_NAME) && t.isAlive()))
                .isEmpty();
    }
}
