package org.treps.track.roomlight;

import java.nio.file.Path;
import java.util.List;
import java.util.Random;
import org.opencv.core.CvType;
import org.opencv.core.Mat;
import org.opencv.imgcodecs.Imgcodecs;
import org.treps.model.CameraRig;
import org.treps.model.RigCamera;
import org.treps.model.RoomLight;
import org.treps.track.CameraSettingsFile;
import org.treps.track.OpenCv;
import org.treps.track.PinholeCamera;
import org.treps.track.PixelPoint;
import org.treps.track.WindowEye.Vec;

/**
 * Lamps at known places in front of the three-camera rig of src/test/resources/track/multicam_arc (rig.properties:
 * cam0 straight out, cam1 0.45 m to the left turned 40 degrees left, cam2 to the right turned right, all tipped 8
 * down), and each camera's frame of them as a webcam would deliver it: the camera's own photograph from that replay,
 * darkened to a dim room, with each lamp a sphere seen through {@link PinholeCamera} (the pose convention the
 * estimator must share) whose core clips and whose halo keeps its colour; sRGB, 8 bits, seeded sensor noise.
 */
public final class RigRoomScene {
    public static final Path RIG = Path.of("src/test/resources/track/multicam_arc/rig.properties");
    static final int WIDTH = 320, HEIGHT = 240;
    /** The photographs' share of the light: a dim gallery (its brightest pixel well under the estimator's threshold). */
    static final double BACKGROUND = 0.3;
    /** The halo's level at the core's edge, and how fast it falls (degrees): unclipped, so it keeps the lamp's colour. */
    static final double HALO = 0.55, HALO_DEGREES = 0.5;

    /** A lamp: its centre in the screen frame (m), radius (m) and linear Rec. 709 colour. */
    public record Lamp(String name, double x, double y, double z, double radius, double r, double g, double b) {
        /** Towards it from the canvas centre: the direction the estimate should give. */
        public double[] direction() {
            double len = Math.sqrt(x * x + y * y + z * z);
            return new double[] {x / len, y / len, z / len};
        }

        public double degreesTo(RoomLight.Lamp l) {
            double[] d = direction();
            return Math.toDegrees(Math.acos(Math.min(1, d[0] * l.x() + d[1] * l.y() + d[2] * l.z())));
        }

        double chromaticityErrorOf(RoomLight.Lamp l) {
            double[] a = RoomScene.xy(r, g, b), e = RoomScene.xy(l.red(), l.green(), l.blue());
            return Math.hypot(a[0] - e[0], a[1] - e[1]);
        }

        Vec centre() { return new Vec(x, y, z); }
    }

    public static final Lamp LEFT = new Lamp("left", -2.8, 0.9, 1.8, 0.12, 1, 0.62, 0.32);        // cam1 only
    static final Lamp SHARED = new Lamp("shared", -1.6, 1.2, 4.8, 0.14, 0.7, 0.85, 1);     // cam0 and cam1
    static final Lamp CENTRE = new Lamp("centre", 0.2, 0.7, 3.0, 0.08, 0.75, 1, 0.55);     // cam0 only
    static final Lamp RIGHT = new Lamp("right", 2.8, 0.9, 1.8, 0.12, 1, 0.8, 0.6);         // cam2 only
    static final Lamp FAINT = new Lamp("faint", 2.0, 0.5, 3.0, 0.05, 1, 1, 1);             // cam2 only, the smallest
    static final List<Lamp> LAMPS = List.of(LEFT, SHARED, CENTRE, RIGHT, FAINT);

    public static CameraRig rig() { return CameraSettingsFile.loadRig(RIG); }

    static PinholeCamera pinhole(RigCamera c) { return new PinholeCamera(c.pose(), c.fovDegrees(), WIDTH, HEIGHT); }

    /** Where camera {@code c} sees {@code lamp}'s centre, or null when behind it. */
    public static PixelPoint pixel(RigCamera c, Lamp lamp) { return pinhole(c).project(lamp.centre()); }

    /** Whether {@code c} sees the whole lamp and its halo ({@code margin} px inside the frame). */
    static boolean sees(RigCamera c, Lamp lamp, double margin) {
        PixelPoint p = pixel(c, lamp);
        return p != null && p.x() > margin && p.x() < WIDTH - margin && p.y() > margin && p.y() < HEIGHT - margin;
    }

    /** Camera {@code i}'s frame: 8-bit BGR (the caller releases it). */
    public static Mat frame(CameraRig rig, int i, long seed) {
        OpenCv.load();
        Path photo = RIG.resolveSibling("cam" + i).resolve("0000.jpg");
        Mat bg = Imgcodecs.imread(photo.toString(), Imgcodecs.IMREAD_COLOR);
        if (bg.empty() || bg.cols() != WIDTH || bg.rows() != HEIGHT) throw new IllegalStateException("cannot read " + photo);
        byte[] px = new byte[WIDTH * HEIGHT * 3];
        bg.get(0, 0, px);
        bg.release();
        PinholeCamera cam = pinhole(rig.get(i));
        Random noise = new Random(seed);
        for (int v = 0; v < HEIGHT; v++) {
            for (int u = 0; u < WIDTH; u++) {
                Vec ray = cam.ray(new PixelPoint(u + 0.5, v + 0.5), false).direction();
                double[] rgb = new double[3];
                int o = 3 * (v * WIDTH + u);
                for (int c = 0; c < 3; c++) rgb[c] = BACKGROUND * RoomLightEstimator.linear(px[o + 2 - c]);
                for (Lamp l : LAMPS) {
                    Vec d = l.centre().minus(cam.origin());
                    double angle = Math.toDegrees(Math.acos(Math.min(1, ray.dot(d.unit()))));
                    double core = Math.toDegrees(Math.asin(l.radius() / d.length()));
                    // the core clips (a lamp is far brighter than the sensor's range); the lens's glare around it does not
                    double k = angle <= core ? 20 : HALO * Math.exp(-(angle - core) / HALO_DEGREES);
                    rgb[0] += k * l.r();
                    rgb[1] += k * l.g();
                    rgb[2] += k * l.b();
                }
                for (int c = 0; c < 3; c++) {
                    double s = srgb(Math.min(1, rgb[c])) * 255 + noise.nextGaussian();
                    px[o + 2 - c] = (byte) Math.max(0, Math.min(255, Math.round(s)));
                }
            }
        }
        Mat m = new Mat(HEIGHT, WIDTH, CvType.CV_8UC3);
        m.put(0, 0, px);
        return m;
    }

    private static double srgb(double linear) {
        return linear <= 0.0031308 ? 12.92 * linear : 1.055 * Math.pow(linear, 1 / 2.4) - 0.055;
    }

    private RigRoomScene() {}
}
