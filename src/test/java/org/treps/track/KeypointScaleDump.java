package org.treps.track;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.condition.EnabledIfSystemProperty;
import org.opencv.core.Core;
import org.opencv.core.CvType;
import org.opencv.core.Mat;
import org.opencv.core.MatOfByte;
import org.opencv.core.MatOfInt;
import org.opencv.core.Scalar;
import org.opencv.core.Size;
import org.opencv.imgcodecs.Imgcodecs;
import org.opencv.imgproc.Imgproc;

/**
 * Measuring aid, not a check: how far apart BlazeFace puts a face's eye keypoints, against the pupils marked by hand on
 * real portraits, at the sizes a webcam across a room sees (pupils 6-16 px apart in a 320x240 frame) and in the
 * tiled detector's closer look. Each portrait (file and its pupils, from -Dtreps.faces=file.csv: path,lx,ly,rx,ry) is
 * scaled so its pupils are P px apart, placed at a random sub-pixel spot, given sensor noise and a webcam's JPEG, then
 * looked at as the tracker follows a face. Writes target/keypoint-scale.md. Run through scripts/keypoint-scale.sh.
 * With -Dtreps.pointSampled=true the portrait is shrunk by sampling single points, as the replay scripts paste faces,
 * instead of averaging each pixel's area as a camera's sensor does.
 */
@EnabledIfSystemProperty(named = "treps.dump", matches = "true")
class KeypointScaleDump {
    private static final double[] SPACINGS = {6, 7, 8, 10, 12, 14, 16};
    private static final double[] LOOKS = {2.0, 2.5, TiledBlazeFaceDetector.FOLLOW_WIDTHS, 4.0};
    private static final int TRIALS = 12;

    record Portrait(String path, double lx, double ly, double rx, double ry) {
        double spacing() { return Math.hypot(rx - lx, ry - ly); }
    }

    @Test
    void keypointSpacingAgainstMarkedPupils() throws IOException {
        List<Portrait> portraits = new ArrayList<>();
        for (String line : Files.readAllLines(Path.of(System.getProperty("treps.faces")))) {
            if (line.isBlank() || line.startsWith("#")) continue;
            String[] c = line.split(",");
            portraits.add(new Portrait(c[0].trim(), Double.parseDouble(c[1]), Double.parseDouble(c[2]), Double.parseDouble(c[3]), Double.parseDouble(c[4])));
        }
        StringBuilder sb = new StringBuilder("| portrait |");
        for (double z : LOOKS) sb.append(String.format(Locale.ROOT, " look %.1f widths: spacing / pupils (mean, sd, n) |", z));
        sb.append("\n|---|").append("---|".repeat(LOOKS.length)).append('\n');
        double[][] all = new double[LOOKS.length][3];
        double[][] bySize = new double[SPACINGS.length][3];
        int follow = java.util.Arrays.binarySearch(LOOKS, TiledBlazeFaceDetector.FOLLOW_WIDTHS);
        Random rng = new Random(11);
        try (BlazeFaceDetector net = new BlazeFaceDetector()) {
            Core.setRNGSeed(11);  // the sensor noise comes from OpenCV's own generator (loaded with the network)
            for (Portrait p : portraits) {
                Mat grey = Imgcodecs.imread(p.path(), Imgcodecs.IMREAD_GRAYSCALE);
                if (grey.empty()) throw new IOException("cannot read " + p.path());
                double[][] stats = new double[LOOKS.length][3];
                for (int k = 0; k < SPACINGS.length; k++)
                    for (int t = 0; t < TRIALS; t++) {
                        double spacing = SPACINGS[k];
                        double u = 100 + 120 * rng.nextDouble(), v = 80 + 80 * rng.nextDouble();
                        Mat frame = webcamFrame(grey, p, spacing, u, v, rng);
                        Mat colour = new Mat();
                        Imgproc.cvtColor(frame, colour, Imgproc.COLOR_GRAY2BGR);
                        double faceW = spacing / 0.43;  // the astronaut's pupils span 0.43 of her face's width
                        for (int z = 0; z < LOOKS.length; z++) {
                            FaceCandidate f = follow(net, colour, u, v, faceW, LOOKS[z]);
                            if (f == null || !f.hasEyes()) continue;
                            double r = f.imageLeftEye().distance(f.imageRightEye()) / spacing;
                            add(stats[z], r);
                            add(all[z], r);
                            if (z == follow) add(bySize[k], r);
                        }
                        frame.release();
                        colour.release();
                    }
                grey.release();
                sb.append("| ").append(Path.of(p.path()).getFileName()).append(" |");
                for (double[] s : stats) sb.append(cell(s));
                sb.append('\n');
            }
        }
        sb.append("| all |");
        for (double[] s : all) sb.append(cell(s));
        sb.append('\n');
        sb.append("\n| pupils apart (px) | the tracker's look: spacing / pupils, every portrait (mean, sd, n) |\n|---|---|\n");
        for (int k = 0; k < SPACINGS.length; k++) sb.append(String.format(Locale.ROOT, "| %.0f |", SPACINGS[k])).append(cell(bySize[k])).append('\n');
        Files.createDirectories(Path.of("target"));
        Files.writeString(Path.of("target/keypoint-scale.md"), sb.toString());
    }

    private static void add(double[] s, double r) {
        s[0]++;
        s[1] += r;
        s[2] += r * r;
    }

    private static String cell(double[] s) {
        double mean = s[1] / s[0], sd = Math.sqrt(Math.max(0, s[2] / s[0] - mean * mean));
        return String.format(Locale.ROOT, " %.3f, %.1f %%, %d |", mean, 100 * sd / mean, (int) s[0]);
    }

    /** Two closer looks as the tracker follows a face: the first around a guess, the second around what it found. */
    private static FaceCandidate follow(BlazeFaceDetector net, Mat colour, double u, double v, double faceW, double widths) {
        Box guess = new Box(u - faceW / 2, v - faceW / 2, faceW, faceW);
        FaceCandidate f = TiledBlazeFaceDetector.look(net, colour, guess, widths);
        return f == null ? null : TiledBlazeFaceDetector.look(net, colour, f.box(), widths);
    }

    /** The portrait scaled so its pupils are {@code spacing} px apart with their midpoint at (u, v), noised and JPEG'd. */
    private static Mat webcamFrame(Mat grey, Portrait p, double spacing, double u, double v, Random rng) {
        double s = spacing / p.spacing();
        double mx = (p.lx() + p.rx()) / 2, my = (p.ly() + p.ry()) / 2;
        // a sensor integrates over its pixels: area-average down first, then place to a sub-pixel
        Mat small = new Mat();
        if (Boolean.getBoolean("treps.pointSampled")) Imgproc.resize(grey, small, new Size(), s, s, Imgproc.INTER_LINEAR);
        else Imgproc.resize(grey, small, new Size(), s, s, Imgproc.INTER_AREA);
        double sx = small.cols() / (double) grey.cols(), sy = small.rows() / (double) grey.rows();
        Mat m = new Mat(2, 3, CvType.CV_64F);
        m.put(0, 0, 1, 0, u - (mx + 0.5) * sx + 0.5, 0, 1, v - (my + 0.5) * sy + 0.5);
        Mat frame = new Mat();
        Imgproc.warpAffine(small, frame, m, new Size(320, 240), Imgproc.INTER_LINEAR, Core.BORDER_REPLICATE, new Scalar(0));
        small.release();
        Mat noise = new Mat(frame.size(), CvType.CV_32F);
        Core.randn(noise, 0, 3);
        Mat f32 = new Mat();
        frame.convertTo(f32, CvType.CV_32F);
        Core.add(f32, noise, f32);
        f32.convertTo(frame, CvType.CV_8U);
        MatOfByte jpeg = new MatOfByte();
        Imgcodecs.imencode(".jpg", frame, jpeg, new MatOfInt(Imgcodecs.IMWRITE_JPEG_QUALITY, 70));
        Mat out = Imgcodecs.imdecode(jpeg, Imgcodecs.IMREAD_GRAYSCALE);
        m.release(); frame.release(); noise.release(); f32.release(); jpeg.release();
        return out;
    }
}
