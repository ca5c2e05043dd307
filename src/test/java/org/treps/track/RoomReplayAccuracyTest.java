package org.treps.track;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.treps.model.CameraSettings;
import org.treps.model.CameraSettings.Detector;

/**
 * The gallery-room replays (make_room_replays.py: far faces of 18-45 px over a textured wall) and the busy rooms
 * (make_busy_replays.py: 18-90 px over real photographs, uneven light, noise, JPEG), with default settings (mirroring
 * off only because the truth is in camera pixels). The default detector must find the owner in 95% of the frames
 * within 3 px, and no wrong face may hold the view for more than 0.2 s; the others are measured for
 * docs/head-tracking.md (table in target/room-accuracy.md).
 */
class RoomReplayAccuracyTest {
    private static final List<Replay.Accuracy> TABLE = new ArrayList<>();

    static CameraSettings defaults(Detector d) {
        return CameraSettings.defaults().withMirror(false).withDetector(d);
    }

    @ParameterizedTest(name = "{0} on {1}")
    @CsvSource({
            // detector, replay, min detection rate, max mean error px, longest a wrong face may hold the view s
            "BLAZEFACE_TILED, walk_across,  0.95, 3.0, 0.2",
            "BLAZEFACE_TILED, approach,     0.95, 3.0, 0.2",
            "BLAZEFACE_TILED, crowd,        0.95, 3.0, 0.2",
            "BLAZEFACE_TILED, leave_return, 0.95, 3.0, 0.2",
            // the busy rooms (make_busy_replays.py): real photographs behind, a lamp's uneven light, noise, JPEG
            "BLAZEFACE_TILED, busy_walk,         0.95, 3.0, 0.2",
            "BLAZEFACE_TILED, busy_still,        0.95, 3.0, 0.2",
            "BLAZEFACE_TILED, busy_leave_return, 0.95, 3.0, 0.2",
            // the portrait, on the wall from the first frame, owns the empty room for at most its first 0.2 s, while the
            // drift test cannot yet tell it from a visitor standing there when the kiosk started
            "BLAZEFACE_TILED, busy_portrait,     0.95, 3.0, 0.2",
            "BLAZEFACE_TILED, busy_small_owner,  0.95, 3.0, 0.2",
    })
    void theDetectorFindsFarVisitors(Detector detector, String name, double minRate, double maxMean, double maxFalseSeconds) {
        Replay replay = new Replay(name);
        CameraSettings settings = defaults(detector);
        Replay.Accuracy a = Replay.accuracy(replay, replay.run(settings), settings);
        synchronized (TABLE) {
            TABLE.add(a);
        }
        assertThat(a.detectionRate()).as("detection rate").isGreaterThanOrEqualTo(minRate);
        if (minRate > 0) assertThat(a.meanError()).as("mean eye error px").isLessThanOrEqualTo(maxMean);
        assertThat(a.longestFalseSeconds()).as("longest a wrong face held the view, s").isLessThanOrEqualTo(maxFalseSeconds);
    }

    /** The short-range model alone, over the whole frame, never sees a visitor this far away: why the tiles exist. */
    @org.junit.jupiter.api.Test
    void theShortRangeModelAloneMissesTheFarVisitor() {
        Replay replay = new Replay("walk_across");
        CameraSettings settings = defaults(Detector.BLAZEFACE);
        Replay.Accuracy a = Replay.accuracy(replay, replay.run(settings), settings);
        synchronized (TABLE) {
            TABLE.add(a);
        }
        assertThat(a.detectionRate()).isLessThan(0.5);
    }

    /** Every detector on every room replay, for the table in docs/head-tracking.md (-Pheavy: about two minutes). */
    @ParameterizedTest(name = "{0} measured on the room replays")
    @org.junit.jupiter.params.provider.EnumSource(Detector.class)
    @org.junit.jupiter.api.condition.EnabledIfSystemProperty(named = "treps.test.heavy", matches = "true")
    void everyDetectorIsMeasured(Detector detector) {
        for (String name : new String[] {"walk_across", "approach", "crowd", "leave_return", "busy_walk", "busy_still", "busy_leave_return",
                "busy_portrait", "busy_small_owner"}) {
            Replay replay = new Replay(name);
            CameraSettings settings = defaults(detector);
            Replay.Accuracy a = Replay.accuracy(replay, replay.run(settings), settings);
            synchronized (TABLE) {
                TABLE.add(a);
            }
        }
    }

    @AfterAll
    static void writeTable() throws IOException {
        StringBuilder sb = new StringBuilder("| detector | replay | detected | mean error px | max error px | mean ms | longest false owner s |\n|---|---|---|---|---|---|---|\n");
        TABLE.stream().sorted(java.util.Comparator.comparing((Replay.Accuracy a) -> a.detector().cliName()).thenComparing(Replay.Accuracy::replay))
                .forEach(a -> sb.append(String.format(Locale.ROOT, "| %s | %s | %.0f%% | %.1f | %.1f | %.1f | %.2f |%n", a.detector().cliName(), a.replay(),
                        100 * a.detectionRate(), a.meanError(), a.maxError(), a.meanMillis(), a.longestFalseSeconds())));
        Files.createDirectories(Path.of("target"));
        Files.writeString(Path.of("target/room-accuracy.md"), sb.toString());
    }
}
