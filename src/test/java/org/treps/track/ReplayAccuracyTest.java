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
 * Detection rate and eye-point error of each detector against the ground truth of the synthetic replays.
 * The bounds are what each detector reaches here with a margin; docs/head-tracking.md quotes the table this
 * test writes to target/track-accuracy.md.
 */
class ReplayAccuracyTest {
    private static final List<Replay.Accuracy> TABLE = new ArrayList<>();

    @ParameterizedTest(name = "{0} on {1}, eye y {2}, refined {3}")
    @CsvSource({
            // detector, replay, eye y, refine eyes, min detection rate, max mean error (face widths), max single error (face widths)
            // the seed's heuristic eye point (0.5, 0.3) of the box: a steady offset of about 4 px at these sizes
            "HAAR,      still,    0.3, false,   1.00, 0.12, 0.15",
            "HAAR,      moving,   0.3, false,   0.95, 0.12, 0.20",
            "HAAR,      textured, 0.3, false,   0.90, 0.12, 0.20",
            "HAAR_ALT2, still,    0.3, false,   1.00, 0.12, 0.15",
            "HAAR_ALT2, moving,   0.3, false,   0.95, 0.12, 0.20",
            "HAAR_ALT2, textured, 0.3, false,   0.90, 0.12, 0.20",
            "LBP,       still,    0.3, false,   1.00, 0.12, 0.15",
            // the improved LBP cascade's window is 45 px: the moving head shrinks to 45 px and is then missed
            "LBP,       moving,   0.3, false,   0.45, 0.12, 0.20",
            // with the eye y calibrated to where each cascade puts the pupils in its box
            "HAAR,      still,    0.375, false, 1.00, 0.03, 0.05",
            "HAAR,      moving,   0.375, false, 0.95, 0.03, 0.05",
            "HAAR_ALT2, moving,   0.375, false, 0.95, 0.03, 0.05",
            "LBP,       still,    0.25, false,  1.00, 0.04, 0.06",
            // the eye cascade inside the face box (faces enlarged to 120 px first)
            "HAAR,      still,    0.3,   true,  1.00, 0.03, 0.05",
            "HAAR,      moving,   0.3,   true,  0.95, 0.03, 0.05",
            "HAAR_ALT2, moving,   0.3,   true,  0.95, 0.03, 0.05",
            "LBP,       still,    0.3,   true,  1.00, 0.03, 0.07",
            // BlazeFace with its eye keypoints (and a zoomed second look) needs no calibration, tilted or not
            "BLAZEFACE, still,    0.3, true ,   1.00, 0.04, 0.06",
            "BLAZEFACE, moving,   0.3, true ,   0.95, 0.04, 0.06",
            "BLAZEFACE, textured, 0.3, true ,   1.00, 0.04, 0.06",
            "BLAZEFACE, tilted,   0.3, true ,   0.95, 0.04, 0.06",
    })
    void detectorFindsTheEyesOfTheReplay(Detector detector, String replayName, double eyeY, boolean refine, double minRate, double maxMean, double maxSingle) {
        Replay replay = new Replay(replayName);
        CameraSettings settings = Replay.settings(detector).withEyePosition(0.5, eyeY).withRefineEyes(refine);
        List<Replay.Step> steps = replay.run(settings);
        Replay.Accuracy a = Replay.accuracy(replay, steps, settings);
        synchronized (TABLE) {
            TABLE.add(a);
        }
        assertThat(a.detectionRate()).as("detection rate").isGreaterThanOrEqualTo(minRate);
        assertThat(a.meanErrorPerFaceWidth()).as("mean eye error / face width").isLessThanOrEqualTo(maxMean);
        double maxRel = steps.stream().filter(s -> s.event().rawEye() != null && s.truth().present())
                .mapToDouble(s -> s.event().rawEye().distance(s.truth().eye()) / s.truth().faceWidth()).max().orElse(0);
        assertThat(maxRel).as("largest eye error / face width").isLessThanOrEqualTo(maxSingle);
    }

    /** Cascades are trained on upright faces: on the rolling head they lose many frames, which is why BlazeFace exists. */
    @ParameterizedTest
    @CsvSource({"HAAR", "LBP"})
    void cascadesLoseTheTiltedHead(Detector detector) {
        Replay replay = new Replay("tilted");
        Replay.Accuracy a = Replay.accuracy(replay, replay.run(Replay.settings(detector)), Replay.settings(detector));
        synchronized (TABLE) {
            TABLE.add(a);
        }
        assertThat(a.detectionRate()).isLessThan(0.9);
    }

    @AfterAll
    static void writeTable() throws IOException {
        StringBuilder sb = new StringBuilder("| detector | eye point | replay | detected | mean error px | max error px | mean error / face width |\n|---|---|---|---|---|---|---|\n");
        TABLE.stream().sorted((x, y) -> (x.detector() + x.eyePoint() + x.replay()).compareTo(y.detector() + y.eyePoint() + y.replay())).forEach(a ->
                sb.append(String.format(Locale.ROOT, "| %s | %s | %s | %.0f%% | %.1f | %.1f | %.3f |%n", a.detector().name().toLowerCase(Locale.ROOT).replace('_', '-'),
                        a.eyePoint(), a.replay(), 100 * a.detectionRate(), a.meanError(), a.maxError(), a.meanErrorPerFaceWidth())));
        Path out = Path.of("target", "track-accuracy.md");
        Files.createDirectories(out.getParent());
        Files.writeString(out, sb.toString());
    }
}
