package org.treps.track.roomlight;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.opencv.core.Mat;
import org.opencv.imgcodecs.Imgcodecs;
import org.treps.model.CameraSettings;
import org.treps.model.RoomLight;
import org.treps.track.OpenCv;

/**
 * The Blender room of src/test/resources/roomlight (made by make_room.py there): its lamps as built, the camera
 * that saw them, and the frames. Ground truth for the room-light tests.
 */
final class RoomScene {
    static final Path DIR = Path.of("src/test/resources/roomlight");
    /** Where make_room.py puts the camera: at the painting's centre, 1 cm out, 60 degrees across. */
    static final double CAMERA_Z = 0.01, FOV = 60;

    /** One lamp as Blender rendered it: position (screen frame, m), linear Rec. 709 colour, emission strength, radius. */
    record Lamp(String name, double x, double y, double z, double r, double g, double b, double emission, double radius) {
        double[] direction() {
            double dz = z - CAMERA_Z, len = Math.sqrt(x * x + y * y + dz * dz);
            return new double[] {x / len, y / len, dz / len};
        }

        /** Luminance times solid angle at the camera: what ranks the lamps. */
        double strength() {
            double d2 = x * x + y * y + (z - CAMERA_Z) * (z - CAMERA_Z);
            return emission * RoomLight.luminance(r, g, b) * Math.PI * radius * radius / d2;
        }

        double degreesTo(RoomLight.Lamp l) {
            double[] d = direction();
            return Math.toDegrees(Math.acos(Math.min(1, d[0] * l.x() + d[1] * l.y() + d[2] * l.z())));
        }

        double chromaticityErrorOf(RoomLight.Lamp l) {
            double[] a = xy(r, g, b), e = xy(l.red(), l.green(), l.blue());
            return Math.hypot(a[0] - e[0], a[1] - e[1]);
        }
    }

    /** The camera of the renders: its field of view and its place at the painting's centre. */
    static CameraSettings camera() {
        return CameraSettings.defaults().with(CameraSettings.FOV_DEGREES, FOV).with(CameraSettings.CAMERA_X_M, 0.0)
                .with(CameraSettings.CAMERA_Y_M, 0.0).with(CameraSettings.CAMERA_Z_M, CAMERA_Z);
    }

    static List<Lamp> lamps() {
        try {
            return Files.readAllLines(DIR.resolve("lamps.csv")).stream().skip(1).map(line -> {
                String[] p = line.split(",");
                double[] v = new double[8];
                for (int i = 0; i < 8; i++) v[i] = Double.parseDouble(p[i + 1]);
                return new Lamp(p[0], v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7]);
            }).toList();
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    static Lamp lamp(String name) { return lamps().stream().filter(l -> l.name().equals(name)).findFirst().orElseThrow(); }

    /** A frame as the webcam would deliver it: 8-bit sRGB BGR. */
    static Mat frame(String name) {
        OpenCv.load();
        Mat m = Imgcodecs.imread(DIR.resolve(name + ".png").toString(), Imgcodecs.IMREAD_COLOR);
        if (m.empty()) throw new IllegalStateException("cannot read " + name + ".png");
        return m;
    }

    /** CIE 1931 xy of linear Rec. 709 RGB. */
    static double[] xy(double r, double g, double b) {
        double x = 0.4124 * r + 0.3576 * g + 0.1805 * b, y = 0.2126 * r + 0.7152 * g + 0.0722 * b, z = 0.0193 * r + 0.1192 * g + 0.9505 * b;
        double s = x + y + z;
        return new double[] {x / s, y / s};
    }

    private RoomScene() {}
}
