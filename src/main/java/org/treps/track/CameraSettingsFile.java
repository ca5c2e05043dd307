package org.treps.track;

import java.io.IOException;
import java.io.Reader;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import java.util.Properties;
import org.treps.io.AtomicFiles;
import org.treps.model.BadInputException;
import org.treps.model.CameraSettings;
import org.treps.model.CameraSettings.Detector;
import org.treps.model.CameraSettings.Eye;
import org.treps.model.CameraSettings.TrackingMode;
import org.treps.model.CameraSettings.WindowSize;

/**
 * Reads and writes {@link CameraSettings} as a java.util.Properties file, by default
 * ~/.config/treps/camera.properties. Missing keys take the defaults, so an old file keeps working; a bad value
 * is a {@link BadInputException} naming the file and the key.
 */
public final class CameraSettingsFile {
    private CameraSettingsFile() {}

    /** ~/.config/treps/camera.properties (honouring $XDG_CONFIG_HOME). */
    public static Path defaultPath() {
        String xdg = System.getenv("XDG_CONFIG_HOME");
        Path base = xdg != null && !xdg.isBlank() ? Path.of(xdg) : Path.of(System.getProperty("user.home"), ".config");
        return base.resolve("treps").resolve("camera.properties");
    }

    /** The settings in {@code file}, or the defaults when it does not exist. */
    public static CameraSettings load(Path file) {
        if (!Files.exists(file)) return CameraSettings.defaults();
        Properties p = new Properties();
        try (Reader in = Files.newBufferedReader(file, StandardCharsets.UTF_8)) {
            p.load(in);
        } catch (IOException | IllegalArgumentException e) {
            throw new BadInputException(file, "cannot read camera settings: " + e.getMessage(), e);
        }
        CameraSettings d = CameraSettings.defaults();
        Values v = new Values(file, p);
        try {
            return new CameraSettings(v.integer("camera.index", d.cameraIndex()),
                    v.parse("camera.windowSize", d.windowSize(), WindowSize::parse),
                    v.integer("tracking.size", d.trackingSize()),
                    v.parse("tracking.detector", d.detector(), t -> Detector.valueOf(upper(t))),
                    v.parse("tracking.mode", d.trackingMode(), t -> TrackingMode.valueOf(upper(t))),
                    v.integer("tracking.threshold", d.threshold()),
                    v.decimal("eye.scaleFactor", d.scaleFactor()),
                    v.decimal("eye.x", d.eyeX()), v.decimal("eye.y", d.eyeY()),
                    v.parse("eye.choice", d.eye(), t -> Eye.valueOf(upper(t))),
                    v.parse("eye.refine", d.refineEyes(), CameraSettingsFile::bool),
                    v.parse("camera.mirror", d.mirror(), CameraSettingsFile::bool),
                    v.decimal("painting.rotationX", d.rotationX()), v.decimal("painting.rotationY", d.rotationY()),
                    v.decimal("smoothing.minCutoffHz", d.minCutoffHz()), v.decimal("smoothing.beta", d.beta()),
                    v.decimal("loss.holdSeconds", d.holdSeconds()), v.decimal("loss.easeSeconds", d.easeSeconds()),
                    v.decimal("calibration.centreX", d.centreX()), v.decimal("calibration.centreY", d.centreY()));
        } catch (BadInputException e) {
            if (e.file() != null) throw e;
            throw new BadInputException(file, e.getMessage());
        }
    }

    /** Writes {@code s} to a temporary file beside {@code file}, then moves it into place (AtomicFiles). */
    public static void save(CameraSettings s, Path file) {
        Properties p = new Properties();
        p.setProperty("camera.index", Integer.toString(s.cameraIndex()));
        p.setProperty("camera.windowSize", s.windowSize().toString());
        p.setProperty("camera.mirror", Boolean.toString(s.mirror()));
        p.setProperty("tracking.size", Integer.toString(s.trackingSize()));
        p.setProperty("tracking.detector", s.detector().name().toLowerCase(Locale.ROOT));
        p.setProperty("tracking.mode", s.trackingMode().name().toLowerCase(Locale.ROOT));
        p.setProperty("tracking.threshold", Integer.toString(s.threshold()));
        p.setProperty("eye.scaleFactor", Double.toString(s.scaleFactor()));
        p.setProperty("eye.x", Double.toString(s.eyeX()));
        p.setProperty("eye.y", Double.toString(s.eyeY()));
        p.setProperty("eye.choice", s.eye().name().toLowerCase(Locale.ROOT));
        p.setProperty("eye.refine", Boolean.toString(s.refineEyes()));
        p.setProperty("painting.rotationX", Double.toString(s.rotationX()));
        p.setProperty("painting.rotationY", Double.toString(s.rotationY()));
        p.setProperty("smoothing.minCutoffHz", Double.toString(s.minCutoffHz()));
        p.setProperty("smoothing.beta", Double.toString(s.beta()));
        p.setProperty("loss.holdSeconds", Double.toString(s.holdSeconds()));
        p.setProperty("loss.easeSeconds", Double.toString(s.easeSeconds()));
        p.setProperty("calibration.centreX", Double.toString(s.centreX()));
        p.setProperty("calibration.centreY", Double.toString(s.centreY()));
        AtomicFiles.write(file, temp -> {
            try (Writer out = Files.newBufferedWriter(temp, StandardCharsets.UTF_8)) {
                p.store(out, "TRePS head-tracking settings (docs/head-tracking.md)");
            }
        });
    }

    private static String upper(String t) { return t.trim().toUpperCase(Locale.ROOT).replace('-', '_'); }

    private static boolean bool(String t) {
        return switch (t.trim().toLowerCase(Locale.ROOT)) {
            case "true", "yes", "on", "1" -> true;
            case "false", "no", "off", "0" -> false;
            default -> throw new IllegalArgumentException("not true or false");
        };
    }

    private record Values(Path file, Properties p) {
        interface Parser<T> { T parse(String text); }

        <T> T parse(String key, T fallback, Parser<T> parser) {
            String text = p.getProperty(key);
            if (text == null) return fallback;
            try {
                return parser.parse(text.trim());
            } catch (IllegalArgumentException e) {
                throw new BadInputException(file, key + "=" + text + " is not valid" + (e.getMessage() == null ? "" : ": " + e.getMessage()));
            }
        }

        int integer(String key, int fallback) { return parse(key, fallback, Integer::parseInt); }

        double decimal(String key, double fallback) { return parse(key, fallback, Double::parseDouble); }
    }
}
