package org.treps.ui;

import java.awt.Rectangle;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Properties;
import java.util.logging.Level;

/**
 * What the GUI remembers between runs: last folders, look and feel, window layout. Stored as a
 * properties file under ~/.config/treps/ (or the folder named by the system property
 * {@code treps.config.dir}, which tests point at a temp folder).
 */
final class UiSettings {
    static final String DIR_PROPERTY = "treps.config.dir";
    private final Path file;
    private final Properties values = new Properties();

    private UiSettings(Path file) {
        this.file = file;
    }

    /** The folder settings and the log file live in. */
    /** The head tracker's camera settings, which the calibration dialog writes and the viewers read. */
    static Path cameraSettingsFile() { return configDir().resolve("camera.properties"); }

    static Path configDir() {
        String override = System.getProperty(DIR_PROPERTY);
        if (override != null && !override.isBlank()) return Path.of(override);
        String xdg = System.getenv("XDG_CONFIG_HOME");
        Path base = xdg != null && !xdg.isBlank() ? Path.of(xdg) : Path.of(System.getProperty("user.home"), ".config");
        return base.resolve("treps");
    }

    /** Reads the settings file; a missing or unreadable file gives defaults (and a log line). */
    static UiSettings load() {
        UiSettings s = new UiSettings(configDir().resolve("gui.properties"));
        if (Files.isRegularFile(s.file)) {
            try (InputStream in = Files.newInputStream(s.file)) {
                s.values.load(in);
            } catch (IOException | IllegalArgumentException e) {
                UiLog.get().log(Level.WARNING, "ignoring unreadable settings " + s.file, e);
            }
        }
        return s;
    }

    Path file() { return file; }

    String get(String key, String fallback) { return values.getProperty(key, fallback); }

    void put(String key, String value) {
        if (value == null) values.remove(key);
        else values.setProperty(key, value);
    }

    /** A remembered folder, or the user's home when none is known or it no longer exists. */
    Path folder(String key) {
        String v = values.getProperty("folder." + key);
        if (v != null) {
            Path p = Path.of(v);
            if (Files.isDirectory(p)) return p;
        }
        return Path.of(System.getProperty("user.home"));
    }

    void rememberFolder(String key, Path fileOrFolder) {
        if (fileOrFolder == null) return;
        Path abs = fileOrFolder.toAbsolutePath();
        Path dir = Files.isDirectory(abs) ? abs : abs.getParent();
        if (dir != null) put("folder." + key, dir.toString());
    }

    Rectangle windowBounds() {
        try {
            String[] p = values.getProperty("window.bounds", "").split(",");
            if (p.length != 4) return null;
            Rectangle r = new Rectangle(Integer.parseInt(p[0]), Integer.parseInt(p[1]), Integer.parseInt(p[2]), Integer.parseInt(p[3]));
            return r.width >= 300 && r.height >= 200 ? r : null;
        } catch (NumberFormatException e) {
            return null;
        }
    }

    void windowBounds(Rectangle r) {
        put("window.bounds", r.x + "," + r.y + "," + r.width + "," + r.height);
    }

    int getInt(String key, int fallback) {
        try {
            return Integer.parseInt(values.getProperty(key, Integer.toString(fallback)));
        } catch (NumberFormatException e) {
            return fallback;
        }
    }

    /** Writes through a temp file so a crash never leaves half a settings file. */
    void save() {
        try {
            org.treps.io.AtomicFiles.write(file, temp -> {
                try (OutputStream out = Files.newOutputStream(temp)) {
                    values.store(out, "TRePS designer settings");
                }
            });
        } catch (RuntimeException e) {
            UiLog.get().log(Level.WARNING, "cannot save settings to " + file, e);
        }
    }
}
