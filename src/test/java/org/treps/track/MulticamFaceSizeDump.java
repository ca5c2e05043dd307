package org.treps.track;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Comparator;
import java.util.List;
import java.util.Locale;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.condition.EnabledIfSystemProperty;
import org.opencv.core.Mat;
import org.treps.model.RigCamera;

/**
 * Measuring aid, not a check: how well a face's size gives its depth on the three-camera arc (docs/head-tracking.md,
 * "The three-camera replay and its accuracy"). For each camera's whole faces (truth.csv: in the frame, not cut): the
 * face-size depth from the eye keypoints and from the box width (scaled to the same mean), as ratios to the true depth,
 * their spread and how much the two errors go together; then the keypoints' depth from a look of 1.6 to 4 face widths
 * around the true face. Writes target/multicam-face-sizes.md. Run with -Dtreps.dump=true.
 */
@EnabledIfSystemProperty(named = "treps.dump", matches = "true")
class MulticamFaceSizeDump {
    private static final double[] LOOKS = {1.6, 2.0, 2.5, 3.0, 4.0};

    @Test
    void faceSizesAgainstTheTruth() throws IOException {
        MulticamReplay r = new MulticamReplay();
        List<String> lines = Files.readAllLines(r.folder.resolve("truth.csv"));
        StringBuilder sb = new StringBuilder("| camera | whole faces | keypoint depth / truth (mean, sd) | box depth / truth (mean, sd) | correlation | mean of the two, sd |\n|---|---|---|---|---|---|\n");
        StringBuilder looks = new StringBuilder("\n| camera |");
        for (double z : LOOKS) looks.append(String.format(Locale.ROOT, " look of %.1f widths: keypoint depth / truth (mean, sd) |", z));
        looks.append("\n|---|").append("---|".repeat(LOOKS.length)).append('\n');
        try (BlazeFaceDetector net = new BlazeFaceDetector()) {
            for (int k = 0; k < 3; k++) {
                RigCamera rc = r.rig.get(k);
                PinholeCamera lens = new PinholeCamera(rc.pose(), rc.fovDegrees(), 320, 240);
                Stats eye = new Stats(), box = new Stats();
                double cross = 0;
                Stats[] byLook = new Stats[LOOKS.length];
                for (int z = 0; z < LOOKS.length; z++) byLook[z] = new Stats();
                try (CameraObserver o = new CameraObserver(k, rc, r.settings);
                     ImageSequenceSource src = new ImageSequenceSource(r.folder.resolve("cam" + k), 30, false)) {
                    int i = 0;
                    for (Frame f = src.next(); f != null; f = src.next(), i++) {
                        String[] c = lines.get(i + 1).split(",", -1);
                        MulticamReplay.Truth t = r.truth.get(i);
                        double depth = lens.depth(t.eye());
                        if (t.seen()[k]) {
                            double u = Double.parseDouble(c[6 + 4 * k]), v = Double.parseDouble(c[7 + 4 * k]), fw = Double.parseDouble(c[8 + 4 * k]);
                            for (Sighting s : o.observe(f).sightings()) {
                                if (s.ray().distance(t.eye()) > 0.15 || EyePlacement.cut(s)) continue;
                                double e = s.faceDepthM() / depth, b = fw / s.face().width();
                                eye.add(e);
                                box.add(b);
                                cross += e * b;
                            }
                            Mat colour = FrameProcessor.colourOf(f, false);
                            for (int z = 0; z < LOOKS.length; z++) {
                                double side = Math.max(32, fw * LOOKS[z]);
                                int n = (int) Math.round(side);
                                FaceCandidate best = net.run(colour, (int) Math.round(u - side / 2), (int) Math.round(v - side / 2), n, n).stream()
                                        .filter(g -> g.hasEyes() && Math.hypot(g.box().centreX() - u, g.box().centreY() - v) < fw / 2)
                                        .max(Comparator.comparingDouble(FaceCandidate::confidence)).orElse(null);
                                if (best != null)
                                    byLook[z].add(lens.focalPixels() * DistanceEstimator.EYE_SPACING_M / best.imageLeftEye().distance(best.imageRightEye()) / depth);
                            }
                            colour.release();
                        }
                        f.close();
                    }
                }
                double corr = (cross / eye.n - eye.mean() * box.mean()) / (eye.sd() * box.sd());
                // the box's depth is scaled to the keypoints' mean: what matters is whether their wobbles cancel
                double both = Math.sqrt(Math.pow(eye.sd() / eye.mean(), 2) / 4 + Math.pow(box.sd() / box.mean(), 2) / 4
                        + corr * eye.sd() / eye.mean() * box.sd() / box.mean() / 2);
                sb.append(String.format(Locale.ROOT, "| %d | %d | %.3f, %.1f %% | %.3f, %.1f %% | %.2f | %.1f %% |%n", k, eye.n, eye.mean(),
                        100 * eye.sd() / eye.mean(), box.mean(), 100 * box.sd() / box.mean(), corr, 100 * both));
                looks.append("| ").append(k).append(" |");
                for (Stats s : byLook) looks.append(String.format(Locale.ROOT, " %.3f, %.1f %% |", s.mean(), 100 * s.sd() / s.mean()));
                looks.append('\n');
            }
        }
        Files.createDirectories(Path.of("target"));
        Files.writeString(Path.of("target/multicam-face-sizes.md"), sb.append(looks).toString());
    }

    private static final class Stats {
        int n;
        double sum, squares;

        void add(double x) {
            n++;
            sum += x;
            squares += x * x;
        }

        double mean() { return sum / n; }

        double sd() { return Math.sqrt(Math.max(0, squares / n - mean() * mean())); }
    }
}
