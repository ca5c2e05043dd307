package org.treps.kiosk;

import java.io.IOException;
import java.io.Reader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Properties;
import java.util.Set;
import org.treps.model.BadInputException;

/**
 * The kiosk's own settings, so that a gallery's start-up line can stay {@code treps kiosk PAINTING}: the file
 * {@code ~/.config/treps/kiosk.properties} (keys as the options: {@code locked}, {@code exit-chord},
 * {@code log-file}, {@code status-file}, {@code retry-seconds}); options on the command line win. Kept apart from
 * the camera settings, which describe the camera and the detector, not how the kiosk is run.
 *
 * @param statusFile   null for none
 * @param retrySeconds how often a lost camera is re-opened
 */
public record KioskSettings(boolean locked, String exitChord, Path logFile, Path statusFile, double retrySeconds) {
    private static final Set<String> KEYS = Set.of("locked", "exit-chord", "log-file", "status-file", "retry-seconds");

    public static KioskSettings defaults() {
        return new KioskSettings(false, KioskLock.Chord.DEFAULT, stateDir().resolve("kiosk.log"), null, 3);
    }

    /** ~/.config/treps/kiosk.properties ($XDG_CONFIG_HOME respected; {@code treps.config.dir} overrides, for tests). */
    public static Path defaultPath() {
        String dir = System.getProperty("treps.config.dir");
        if (dir != null && !dir.isBlank()) return Path.of(dir, "kiosk.properties");
        String xdg = System.getenv("XDG_CONFIG_HOME");
        Path base = xdg != null && !xdg.isBlank() ? Path.of(xdg) : Path.of(System.getProperty("user.home"), ".config");
        return base.resolve("treps").resolve("kiosk.properties");
    }

    /** ~/.local/state/treps ($XDG_STATE_HOME respected; {@code treps.state.dir} overrides, for tests). */
    public static Path stateDir() {
        String dir = System.getProperty("treps.state.dir");
        if (dir != null && !dir.isBlank()) return Path.of(dir);
        String xdg = System.getenv("XDG_STATE_HOME");
        Path base = xdg != null && !xdg.isBlank() ? Path.of(xdg) : Path.of(System.getProperty("user.home"), ".local", "state");
        return base.resolve("treps");
    }

    /** The settings in {@code file}, or the defaults when it does not exist. */
    public static KioskSettings load(Path file) {
        KioskSettings d = defaults();
        if (!Files.exists(file)) return d;
        Properties p = new Properties();
        try (Reader in = Files.newBufferedReader(file, StandardCharsets.UTF_8)) {
            p.load(in);
        } catch (IOException | IllegalArgumentException e) {
            throw new BadInputException(file, "cannot read kiosk settings: " + e.getMessage(), e);
        }
        for (String key : p.stringPropertyNames())
            if (!KEYS.contains(key)) throw new BadInputException(file, "unknown kiosk setting \"" + key + "\" (known: " + String.join(", ", KEYS) + ")");
        String locked = p.getProperty("locked", Boolean.toString(d.locked)).trim();
        if (!locked.equals("true") && !locked.equals("false")) throw new BadInputException(file, "locked must be true or false, was \"" + locked + "\"");
        String chord = p.getProperty("exit-chord", d.exitChord).trim();
        try {
            KioskLock.Chord.parse(chord);   // a bad chord is reported now, naming the file, not when the staff need it
        } catch (BadInputException e) {
            throw new BadInputException(file, e.getMessage());
        }
        double retry;
        try {
            retry = Double.parseDouble(p.getProperty("retry-seconds", Double.toString(d.retrySeconds)).trim());
        } catch (NumberFormatException e) {
            throw new BadInputException(file, "retry-seconds must be a number, was \"" + p.getProperty("retry-seconds") + "\"");
        }
        if (!(retry >= 0.1 && retry <= 3600)) throw new BadInputException(file, "retry-seconds must lie in 0.1..3600, was " + retry);
        String log = p.getProperty("log-file"), status = p.getProperty("status-file");
        return new KioskSettings(Boolean.parseBoolean(locked), chord, log == null || log.isBlank() ? d.logFile : Path.of(log.trim()),
                status == null || status.isBlank() ? null : Path.of(status.trim()), retry);
    }
}
