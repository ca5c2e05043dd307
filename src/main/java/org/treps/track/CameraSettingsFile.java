package org.treps.track;

import java.io.IOException;
import java.io.Reader;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Properties;
import org.treps.io.AtomicFiles;
import org.treps.model.BadInputException;
import org.treps.model.CameraSetting;
import org.treps.model.CameraSettings;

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

    /** The settings in {@code file}, or the defaults when it does not exist. */
    public static CameraSettings load(Path file) {
        if (!Files.exists(file)) return CameraSettings.defaults();
        Properties p = new Properties();
        try (Reader in = Files.newBufferedReader(file, StandardCharsets.UTF_8)) {
            p.load(in);
        } catch (IOException | IllegalArgumentException e) {
            throw new BadInputException(file, "cannot read camera settings: " + e.getMessage(), e);
        }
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

    /** Writes {@code s} to a temporary file beside {@code file}, then moves it into place (AtomicFiles). */
    public static void save(CameraSettings s, Path file) {
        Properties p = new Properties();
        for (CameraSetting<?> setting : CameraSettings.SETTINGS) p.setProperty(setting.key(), setting.format(s.get(setting)));
        AtomicFiles.write(file, temp -> {
            try (Writer out = Files.newBufferedWriter(temp, StandardCharsets.UTF_8)) {
                p.store(out, "TRePS head-tracking settings (docs/head-tracking.md)");
            }
        });
    }
}
