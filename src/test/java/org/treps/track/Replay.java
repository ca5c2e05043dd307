package org.treps.track;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.net.URISyntaxException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.treps.model.CameraSettings;

/** A replay from src/test/resources/track/ (made by make_replays.py) with its ground truth, run through the tracker. */
final class Replay {
    /** One row of truth.csv. */
    record Truth(int frame, double seconds, boolean present, PixelPoint eye, double faceWidth, double distanceM) {}

    /** The truth of one frame next to what the tracker made of it. */
    record Step(Truth truth, TrackingEvent event) {}

    final String name;
    final Path folder;
    final List<Truth> truth;
    final double fps;

    Replay(String name) {
        this.name = name;
        try {
            folder = Path.of(Replay.class.getResource("/track/" + name + "/truth.csv").toURI()).getParent();
            truth = new ArrayList<>();
            List<String> lines = Files.readAllLines(folder.resolve("truth.csv"));
            for (String line : lines.subList(1, lines.size())) {
                String[] f = line.split(",");
                truth.add(new Truth(Integer.parseInt(f[0]), Double.parseDouble(f[1]), f[2].equals("1"),
                        new PixelPoint(Double.parseDouble(f[3]), Double.parseDouble(f[4])), Double.parseDouble(f[5]),
                        f.length > 6 ? Double.parseDouble(f[6]) : Double.NaN));
            }
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        } catch (URISyntaxException e) {
            throw new IllegalStateException(e);
        }
        fps = truth.size() > 1 ? 1 / truth.get(1).seconds() : 30;
    }

    /** Settings the replays were made for: camera orientation (truth is unmirrored) and faces of 24 px and up. */
    static CameraSettings settings(CameraSettings.Detector detector) {
        return CameraSettings.defaults().withMirror(false).withTrackingSize(24).withDetector(detector);
    }

    List<Step> run(CameraSettings settings) {
        List<Step> steps = new ArrayList<>();
        try (ImageSequenceSource source = new ImageSequenceSource(folder, fps, false);
             FrameProcessor processor = new FrameProcessor(settings)) {
            for (Frame next = source.next(); next != null; next = source.next()) {
                try (Frame f = next) {
                    steps.add(new Step(truth.get(f.index()), processor.process(f)));
                }
            }
        }
        return steps;
    }

    /**
     * Detection rate and raw eye-point error of one detector on one replay; errors in pixels. longestFalseSeconds is the
     * longest run of frames whose eye point belongs to no one who should own the view (the truth's face is absent, or
     * the point lies more than half its width away): how long a false face, a portrait or another visitor held the view.
     */
    record Accuracy(String replay, CameraSettings.Detector detector, String eyePoint, double detectionRate, double meanError,
                    double maxError, double meanErrorPerFaceWidth, double meanMillis, double longestFalseSeconds) {}

    /** Whether the frame's eye point is someone's who should not own the view. */
    static boolean onSomeoneElse(Step s) {
        if (s.event().rawEye() == null) return false;
        return !s.truth().present() || s.event().rawEye().distance(s.truth().eye()) > 0.5 * s.truth().faceWidth();
    }

    static Accuracy accuracy(Replay r, List<Step> steps, CameraSettings settings) {
        int present = 0, detected = 0, falseRun = 0, longestFalse = 0;
        double sum = 0, max = 0, rel = 0, millis = 0;
        for (Step s : steps) {
            millis += s.event().detectionMillis();
            falseRun = onSomeoneElse(s) ? falseRun + 1 : 0;
            longestFalse = Math.max(longestFalse, falseRun);
            if (!s.truth().present()) continue;
            present++;
            if (s.event().rawEye() == null) continue;
            detected++;
            double e = s.event().rawEye().distance(s.truth().eye());
            sum += e;
            rel += e / s.truth().faceWidth();
            max = Math.max(max, e);
        }
        String eyePoint = !settings.refineEyes() ? String.format(java.util.Locale.ROOT, "box %.2f,%.3f", settings.eyeX(), settings.eyeY())
                : settings.detector().isBlazeFace() ? "keypoints" : "eye cascade";
        return new Accuracy(r.name, settings.detector(), eyePoint, detected / (double) present, detected == 0 ? Double.NaN : sum / detected,
                max, detected == 0 ? Double.NaN : rel / detected, millis / steps.size(), longestFalse / r.fps);
    }
}
