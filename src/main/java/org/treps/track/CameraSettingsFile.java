package org.treps.track;

import java.io.IOException;
import java.io.Reader;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Properties;
import org.treps.io.AtomicFiles;
import org.treps.model.BadInputException;
import org.treps.model.CameraPose;
import org.treps.model.CameraRig;
import org.treps.model.CameraSetting;
import org.treps.model.CameraSettings;
import org.treps.model.RigCamera;

/**
 * Reads and writes {@link CameraSettings} as a java.util.Properties file, by default
 * ~/.config/treps/camera.properties, one key per {@link CameraSettings#SETTINGS} entry. Missing keys take the
 * defaults, so an old file keeps working; a bad value is a {@link BadInputException} naming the file and the key.
 */
public final class CameraSettingsFile {
    private CameraSettingsFile() {}

    /** ~/.config/treps/camera.properties (honouring $XDG_CONFIG_HOME). */
    public static Path defaultPath() {
        String xdg = System.getenv("XDG_CONFIG_HOME");
        Path base = xdg != null && !xdg.isBlank() ? Path.of(xdg) : Path.of(System.getProperty("user.home"), ".config");
        return base.resolve("treps").resolve("camera.properties");
    }

    /** The key that says how many cameras the file describes (1 when absent: today's files). */
    public static final String COUNT_KEY = "cameras.count";
    /** The most cameras a file may list (each one is a tracker thread). */
    public static final int MAX_CAMERAS = 8;

    /** The settings in {@code file}, or the defaults when it does not exist. */
    public static CameraSettings load(Path file) {
        return parse(file, read(file));
    }

    /**
     * The cameras in {@code file}: the first from the single-camera keys ({@code camera.index}, {@code camera.fovDegrees},
     * {@code screen.cameraXM} ...), the others from {@code cameras.N.index, .fovDegrees, .windowSize, .xM, .yM, .zM,
     * .yawDegrees, .pitchDegrees} for N = 1 .. {@code cameras.count} - 1. A file without {@code cameras.count} is one camera.
     */
    public static CameraRig loadRig(Path file) {
        Properties p = read(file);
        CameraSettings s = parse(file, p);
        String countText = p.getProperty(COUNT_KEY, "1").trim();
        int count;
        try {
            count = Integer.parseInt(countText);
        } catch (NumberFormatException e) {
            throw new BadInputException(file, COUNT_KEY + "=" + countText + " is not a whole number");
        }
        if (count < 1 || count > MAX_CAMERAS) throw new BadInputException(file, COUNT_KEY + "=" + count + " is not in 1.." + MAX_CAMERAS);
        List<RigCamera> cameras = new ArrayList<>();
        cameras.add(rigCamera(file, () -> RigCamera.of(s)));
        for (int n = 1; n < count; n++) {
            String prefix = "cameras." + n + ".";
            int index = n;
            for (String k : p.stringPropertyNames())
                if (k.startsWith(prefix) && !EXTRA_KEYS.contains(k.substring(prefix.length())))
                    throw new BadInputException(file, k + " is not a camera key (those are " + String.join(", ", EXTRA_KEYS) + ")");
            cameras.add(rigCamera(file, () -> new RigCamera(
                    CameraSettings.CAMERA_INDEX.parse(p.getProperty(prefix + "index", Integer.toString(index))),
                    number(file, p, prefix + "fovDegrees", s.fovDegrees()),
                    p.getProperty(prefix + "windowSize") == null ? s.windowSize() : CameraSettings.WINDOW_SIZE.parse(p.getProperty(prefix + "windowSize")),
                    new CameraPose(number(file, p, prefix + "xM", 0), number(file, p, prefix + "yM", 0), number(file, p, prefix + "zM", 0),
                            number(file, p, prefix + "yawDegrees", 0), number(file, p, prefix + "pitchDegrees", 0)))));
        }
        try {
            return new CameraRig(cameras);
        } catch (BadInputException e) {
            throw new BadInputException(file, e.getMessage());
        }
    }

    private static final List<String> EXTRA_KEYS = List.of("index", "fovDegrees", "windowSize", "xM", "yM", "zM", "yawDegrees", "pitchDegrees");

    private static RigCamera rigCamera(Path file, java.util.function.Supplier<RigCamera> make) {
        try {
            return make.get();
        } catch (BadInputException e) {
            if (e.file() != null) throw e;
            throw new BadInputException(file, e.getMessage());
        } catch (IllegalArgumentException e) {
            throw new BadInputException(file, "a camera's setting is not valid: " + e.getMessage());
        }
    }

    private static double number(Path file, Properties p, String key, double fallback) {
        String text = p.getProperty(key);
        if (text == null) return fallback;
        try {
            return Double.parseDouble(text.trim());
        } catch (NumberFormatException e) {
            throw new BadInputException(file, key + "=" + text + " is not a number");
        }
    }

    /**
     * Writes the settings and, after the first, the rig's other cameras ({@code cameras.count} and {@code cameras.N.*});
     * the first camera's index, calibration and pose are the settings' own.
     */
    public static void save(CameraSettings s, CameraRig rig, Path file) {
        Properties p = properties(s);
        if (rig.size() > 1) {
            p.setProperty(COUNT_KEY, Integer.toString(rig.size()));
            for (int n = 1; n < rig.size(); n++) {
                RigCamera c = rig.get(n);
                String prefix = "cameras." + n + ".";
                p.setProperty(prefix + "index", Integer.toString(c.index()));
                p.setProperty(prefix + "fovDegrees", Double.toString(c.fovDegrees()));
                p.setProperty(prefix + "windowSize", c.windowSize().toString());
                p.setProperty(prefix + "xM", Double.toString(c.pose().xM()));
                p.setProperty(prefix + "yM", Double.toString(c.pose().yM()));
                p.setProperty(prefix + "zM", Double.toString(c.pose().zM()));
                p.setProperty(prefix + "yawDegrees", Double.toString(c.pose().yawDegrees()));
                p.setProperty(prefix + "pitchDegrees", Double.toString(c.pose().pitchDegrees()));
            }
        }
        store(p, file);
    }

    private static Properties read(Path file) {
        Properties p = new Properties();
        if (!Files.exists(file)) return p;
        try (Reader in = Files.newBufferedReader(file, StandardCharsets.UTF_8)) {
            p.load(in);
        } catch (IOException | IllegalArgumentException e) {
            throw new BadInputException(file, "cannot read camera settings: " + e.getMessage(), e);
        }
        return p;
    }

    private static CameraSettings parse(Path file, Properties p) {
        CameraSettings s = CameraSettings.defaults();
        // the region is checked as a whole (left < right), so the four edges are set together at the end
        double[] region = {s.roiLeft(), s.roiTop(), s.roiRight(), s.roiBottom()};
        try {
            for (CameraSetting<?> setting : CameraSettings.SETTINGS) {
                String text = p.getProperty(setting.key());
                if (text == null) continue;
                Object v;
                try {
                    v = setting.parse(text);
                } catch (IllegalArgumentException e) {
                    throw new BadInputException(file, setting.key() + "=" + text + " is not valid" + (e.getMessage() == null ? "" : ": " + e.getMessage()));
                }
                int edge = java.util.List.of(CameraSettings.ROI_LEFT, CameraSettings.ROI_TOP, CameraSettings.ROI_RIGHT, CameraSettings.ROI_BOTTOM).indexOf(setting);
                if (edge >= 0) region[edge] = (Double) v;
                else s = s.with(setting, v);
            }
            return s.withRegion(region[0], region[1], region[2], region[3]);
        } catch (BadInputException e) {
            if (e.file() != null) throw e;
            throw new BadInputException(file, e.getMessage());
        }
    }

    /**
     * Writes {@code s} to a temporary file beside {@code file}, then moves it into place (AtomicFiles); the other
     * cameras an existing file lists ({@code cameras.*}) are kept.
     */
    public static void save(CameraSettings s, Path file) {
        Properties p = properties(s);
        // the other cameras of a rig file are not the single camera's to drop (the calibration dialog saves this way)
        if (Files.isRegularFile(file)) {
            try {
                Properties old = read(file);
                for (String k : old.stringPropertyNames()) if (k.startsWith("cameras.")) p.setProperty(k, old.getProperty(k));
            } catch (BadInputException unreadable) {
                // an unreadable old file has nothing to keep; it is replaced
            }
        }
        store(p, file);
    }

    private static Properties properties(CameraSettings s) {
        Properties p = new Properties();
        for (CameraSetting<?> setting : CameraSettings.SETTINGS) p.setProperty(setting.key(), setting.format(s.get(setting)));
        return p;
    }

    private static void store(Properties p, Path file) {
        AtomicFiles.write(file, temp -> {
            try (Writer out = Files.newBufferedWriter(temp, StandardCharsets.UTF_8)) {
                p.store(out, "TRePS head-tracking settings (docs/head-tracking.md)");
            }
        });
    }
}
