package org.treps.cli;

import java.util.Arrays;
import java.util.Iterator;
import org.treps.model.CameraSettings;

/**
 * The --detector names as picocli lists them in help and completion, taken from the detectors themselves so that
 * a new one cannot be missing from the help (the help of view and kiosk once named a default that was not it).
 */
final class DetectorNames implements Iterable<String> {
    /** The settings' default detector by its command-line name; an annotation needs a constant, so a test checks it. */
    static final String DEFAULT = "blazeface-tiled";

    @Override public Iterator<String> iterator() {
        return Arrays.stream(CameraSettings.Detector.values()).map(CameraSettings.Detector::cliName).iterator();
    }
}
