package org.treps.track;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.treps.model.CameraSetting;
import org.treps.model.CameraSettings;

/** docs/head-tracking.md's settings table is the one CameraSettings.SETTINGS describes; each setting round-trips its text. */
class CameraSettingsDocsTest {
    static final String START = "<!-- settings table: generated from CameraSettings.SETTINGS (CameraSettingsDocsTest) -->\n";
    static final String END = "<!-- end of settings table -->";

    @Test
    void theDocsTableIsTheSettingsOwn() throws Exception {
        String doc = Files.readString(Path.of("docs/head-tracking.md"));
        int from = doc.indexOf(START), to = doc.indexOf(END);
        assertThat(from).as("docs/head-tracking.md has the settings table markers").isNotNegative();
        String table = doc.substring(from + START.length(), to);
        String expected = CameraSettings.markdownTable();
        if (!table.equals(expected)) {
            Files.createDirectories(Path.of("target"));
            Files.writeString(Path.of("target/head-tracking-settings-table.md"), expected);
        }
        assertThat(table).as("the table between the markers; the expected one is in target/head-tracking-settings-table.md").isEqualTo(expected);
    }

    @Test
    void everySettingsDefaultIsInRangeAndItsTextRoundTrips() {
        CameraSettings d = CameraSettings.defaults();
        for (CameraSetting<?> s : CameraSettings.SETTINGS) {
            Object v = d.get(s);
            assertThat(s.parse(s.format(v))).as(s.key()).isEqualTo(v);
            assertThat(d.with(s, v)).isEqualTo(d);
        }
        assertThat(CameraSettings.DETECTOR.parse("blazeface-full")).isEqualTo(CameraSettings.Detector.BLAZEFACE_FULL);
        assertThat(CameraSettings.DETECTOR.parse("HAAR_ALT2")).as("old files wrote the enum's name").isEqualTo(CameraSettings.Detector.HAAR_ALT2);
    }
}
