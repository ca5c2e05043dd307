package org.treps.track;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.treps.model.BadInputException;
import org.treps.model.CameraSettings;
import org.treps.model.CameraSettings.Detector;
import org.treps.model.CameraSettings.Eye;
import org.treps.model.CameraSettings.TrackingMode;
import org.treps.model.CameraSettings.WindowSize;

class CameraSettingsFileTest {
    @TempDir Path tmp;

    @Test
    void everySettingRoundTrips() {
        CameraSettings s = CameraSettings.defaults().withCameraIndex(2).withWindowSize(WindowSize.W160x120).withTrackingSize(33)
                .withDetector(Detector.HAAR_ALT2).withTrackingMode(TrackingMode.CANNY_PRUNING).withThreshold(17)
                .withScaleFactor(0.7).withEyePosition(0.45, 0.35).withEye(Eye.LEFT).withRefineEyes(true).withMirror(false)
                .withRotation(45, 12.5).withSmoothing(1.7, 0.3).withLossTiming(2.5, 0.25).withCentre(0.4, 0.6);
        Path file = tmp.resolve("conf/treps/camera.properties");
        CameraSettingsFile.save(s, file);
        assertThat(CameraSettingsFile.load(file)).isEqualTo(s);
        try (var list = assertDoesNotLeaveTemporaries(file.getParent())) {
            assertThat(list).containsExactly(file);
        }
    }

    @Test
    void aMissingFileGivesTheDefaultsAndMissingKeysTheirDefault() throws Exception {
        assertThat(CameraSettingsFile.load(tmp.resolve("none.properties"))).isEqualTo(CameraSettings.defaults());
        Path file = Files.writeString(tmp.resolve("old.properties"), "tracking.threshold=9\n");
        assertThat(CameraSettingsFile.load(file)).isEqualTo(CameraSettings.defaults().withThreshold(9));
    }

    @Test
    void badValuesNameTheFileAndTheKey() throws Exception {
        Path file = Files.writeString(tmp.resolve("bad.properties"), "tracking.threshold=300\n");
        assertThatThrownBy(() -> CameraSettingsFile.load(file)).isInstanceOf(BadInputException.class)
                .hasMessage(file + ": camera settings: threshold 300 is out of range (0..255)");
        Path file2 = Files.writeString(tmp.resolve("bad2.properties"), "tracking.detector=sonar\n");
        assertThatThrownBy(() -> CameraSettingsFile.load(file2)).hasMessageStartingWith(file2 + ": tracking.detector=sonar is not valid");
        Path file3 = Files.writeString(tmp.resolve("bad3.properties"), "tracking.size=12\n");
        assertThatThrownBy(() -> CameraSettingsFile.load(file3)).hasMessageContaining("tracking size 12 is out of range (at least 20)");
    }

    @Test
    void theDefaultPathIsUnderTheUsersConfigFolder() {
        assertThat(CameraSettingsFile.defaultPath().toString()).endsWith("treps/camera.properties".replace('/', java.io.File.separatorChar));
    }

    @Test
    void settingsRejectOutOfRangeValues() {
        CameraSettings d = CameraSettings.defaults();
        assertThatThrownBy(() -> d.withScaleFactor(0)).hasMessageContaining("scale factor 0");
        assertThatThrownBy(() -> d.withRotation(91, 0)).hasMessageContaining("painting rotation x 91");
        assertThatThrownBy(() -> d.withEyePosition(0.5, 1.2)).hasMessageContaining("eye y 1.2");
        assertThatThrownBy(() -> d.withCameraIndex(-1)).hasMessageContaining("camera index -1");
        assertThat(WindowSize.parse("640x480")).isEqualTo(WindowSize.W640x480);
        assertThatThrownBy(() -> WindowSize.parse("800x600")).hasMessageContaining("800x600");
    }

    private static java.util.stream.Stream<Path> assertDoesNotLeaveTemporaries(Path dir) throws java.io.UncheckedIOException {
        try {
            return Files.list(dir);
        } catch (java.io.IOException e) {
            throw new java.io.UncheckedIOException(e);
        }
    }
}
