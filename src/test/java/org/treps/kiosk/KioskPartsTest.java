package org.treps.kiosk;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.awt.Canvas;
import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import java.io.IOException;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.treps.model.BadInputException;
import org.treps.track.PixelPoint;
import org.treps.track.TrackState;
import org.treps.track.TrackingEvent;

/** The kiosk's small parts: the exit chord, the rotating log, its settings file and the visitor count. */
class KioskPartsTest {
    @TempDir Path dir;

    private static KeyEvent press(int code, int modifiers) {
        return new KeyEvent(new Canvas(), KeyEvent.KEY_PRESSED, 0, modifiers, code, KeyEvent.CHAR_UNDEFINED);
    }

    @Test void theExitChordMatchesItsKeyWithExactlyItsModifiers() {
        KioskLock.Chord chord = KioskLock.Chord.parse(KioskLock.Chord.DEFAULT);
        int ctrlAlt = InputEvent.CTRL_DOWN_MASK | InputEvent.ALT_DOWN_MASK;
        assertThat(chord.matches(press(KeyEvent.VK_Q, ctrlAlt))).isTrue();
        assertThat(chord.matches(press(KeyEvent.VK_Q, InputEvent.CTRL_DOWN_MASK))).isFalse();
        assertThat(chord.matches(press(KeyEvent.VK_Q, ctrlAlt | InputEvent.SHIFT_DOWN_MASK))).isFalse();
        assertThat(chord.matches(press(KeyEvent.VK_W, ctrlAlt))).isFalse();
        assertThat(chord.matches(press(KeyEvent.VK_ESCAPE, 0))).isFalse();
        KioskLock.Chord f12 = KioskLock.Chord.parse(" Ctrl + Shift + F12 ");
        assertThat(f12.keyCode()).isEqualTo(KeyEvent.VK_F12);
        assertThat(f12.matches(press(KeyEvent.VK_F12, InputEvent.CTRL_DOWN_MASK | InputEvent.SHIFT_DOWN_MASK))).isTrue();
        assertThat(KioskLock.Chord.parse("alt+end").keyCode()).isEqualTo(KeyEvent.VK_END);
    }

    @Test void aChordAVisitorCouldTypeOrThatNamesNoKeyIsRefused() {
        assertThatThrownBy(() -> KioskLock.Chord.parse("Q")).isInstanceOf(BadInputException.class).hasMessageContaining("needs ctrl, alt");
        assertThatThrownBy(() -> KioskLock.Chord.parse("shift+Q")).hasMessageContaining("needs ctrl, alt");
        assertThatThrownBy(() -> KioskLock.Chord.parse("hyper+Q")).hasMessageContaining("unknown modifier \"hyper\"");
        assertThatThrownBy(() -> KioskLock.Chord.parse("ctrl+nosuchkey")).hasMessageContaining("unknown key \"nosuchkey\"");
    }

    @Test void theLogRotatesAtItsLimitKeepingFourOldFilesAndTheNewestLinesInThePlainName() throws IOException {
        Path file = dir.resolve("logs/kiosk.log");
        StringWriter err = new StringWriter();
        try (KioskLog log = KioskLog.open(file, new PrintWriter(err), 2_000)) {
            for (int i = 0; i < 500; i++) log.info(String.format("line %04d of a long run", i));
            log.error("tracker error", new IllegalStateException("deep down"));
        }
        try (Stream<Path> files = Files.list(file.getParent())) {
            assertThat(files.map(p -> p.getFileName().toString()).sorted().toList())
                    .containsExactly("kiosk.log", "kiosk.log.1", "kiosk.log.2", "kiosk.log.3", "kiosk.log.4");
        }
        for (String name : List.of("kiosk.log.1", "kiosk.log.2", "kiosk.log.3", "kiosk.log.4"))
            assertThat(Files.size(file.resolveSibling(name))).as(name).isLessThanOrEqualTo(2_000);
        List<String> newest = Files.readAllLines(file);
        assertThat(newest).anyMatch(l -> l.matches("\\d{4}-\\d\\d-\\d\\dT.*Z ERROR tracker error"));
        assertThat(newest).anyMatch(l -> l.contains("IllegalStateException: deep down"));   // the trace, in the file only
        assertThat(Files.readString(file.resolveSibling("kiosk.log.1")) + Files.readString(file)).contains("line 0499");
        assertThat(String.join("\n", Files.readAllLines(file.resolveSibling("kiosk.log.4")))).doesNotContain("line 0000 ");
        assertThat(err.toString()).contains("treps: line 0000 of a long run").contains("treps: tracker error").doesNotContain("deep down");
    }

    @Test void aRotationThatFailsLeavesTheLogWritingToItsPlainName() throws IOException {
        Path file = dir.resolve("kiosk.log");
        // the oldest generation is a folder with a file in it: deleting it fails, as on a disk gone read-only there
        Files.createDirectories(file.resolveSibling("kiosk.log.4"));
        Files.writeString(file.resolveSibling("kiosk.log.4").resolve("held"), "x");
        StringWriter err = new StringWriter();
        try (KioskLog log = KioskLog.open(file, new PrintWriter(err), 500)) {
            for (int i = 0; i < 40; i++) log.info(String.format("line %04d before and after a failed rotation", i));
        }
        assertThat(err.toString()).contains("cannot rotate the log " + file.toAbsolutePath());
        String kept = Files.readString(file);
        for (int i = 0; i < 40; i++) assertThat(kept).as("every line, the failed rotation's own included").contains(String.format("line %04d ", i));
    }

    @Test void aRepeatedKindOfLineIsLoggedOncePerPeriod() throws IOException {
        Path file = dir.resolve("kiosk.log");
        try (KioskLog log = KioskLog.open(file, new PrintWriter(new StringWriter()))) {
            for (int i = 0; i < 50; i++) log.infoAtMostEvery("ignored Escape", 60, "locked: ignored Escape");
            log.infoAtMostEvery("ignored a mouse button", 60, "locked: ignored a mouse button");
        }
        assertThat(Files.readAllLines(file)).filteredOn(l -> l.contains("ignored")).hasSize(2);
    }

    @Test void theKioskSettingsFileSetsTheDefaultsAndItsMistakesNameIt() throws IOException {
        assertThat(KioskSettings.load(dir.resolve("absent.properties"))).isEqualTo(KioskSettings.defaults());
        Path file = dir.resolve("kiosk.properties");
        Files.writeString(file, "locked = true\nexit-chord = ctrl+shift+F12\nstatus-file = /run/user/1000/treps.json\nretry-seconds = 5\n");
        KioskSettings s = KioskSettings.load(file);
        assertThat(s.locked()).isTrue();
        assertThat(s.exitChord()).isEqualTo("ctrl+shift+F12");
        assertThat(s.statusFile()).isEqualTo(Path.of("/run/user/1000/treps.json"));
        assertThat(s.retrySeconds()).isEqualTo(5);
        assertThat(s.logFile()).isEqualTo(KioskSettings.defaults().logFile());
        Files.writeString(file, "locked = yes\n");
        assertThatThrownBy(() -> KioskSettings.load(file)).hasMessage(file + ": locked must be true or false, was \"yes\"");
        Files.writeString(file, "lockd = true\n");
        assertThatThrownBy(() -> KioskSettings.load(file)).hasMessageStartingWith(file + ": unknown kiosk setting \"lockd\"");
        Files.writeString(file, "exit-chord = Q\n");
        assertThatThrownBy(() -> KioskSettings.load(file)).hasMessageStartingWith(file + ": exit chord \"Q\": needs ctrl");
    }

    private static TrackingEvent event(boolean face, TrackState state) {
        return new TrackingEvent(0, 0, face, state, null, null, new PixelPoint(0, 0), 0, 0, 0, 0, 0, 0, 320, 240, true, Double.NaN);
    }

    @Test void aVisitorIsCountedOnceFromArrivalUntilTheViewRestsAtTheCentre() {
        KioskStatus status = new KioskStatus(null, "replay", true);
        // one visitor who looks away now and then (holding, easing), then a second after the view came to rest
        for (TrackState s : List.of(TrackState.CENTRED, TrackState.TRACKING, TrackState.HOLDING, TrackState.RECOVERING,
                TrackState.TRACKING, TrackState.HOLDING, TrackState.EASING, TrackState.TRACKING, TrackState.HOLDING,
                TrackState.EASING, TrackState.CENTRED, TrackState.CENTRED, TrackState.TRACKING, TrackState.TRACKING))
            status.saw(event(s == TrackState.TRACKING, s));
        assertThat(status.visitorsLastHour()).isEqualTo(2);
        assertThat(status.json()).contains("\"visitors_last_hour\": 2").contains("\"locked\": true").contains("\"source\": \"replay\"");
    }

    @Test void theStatusFileIsJsonWhateverTheSourceIsCalledAndKeepsItsFields() {
        String source = "replay \"visitors\"\\2024\n/caf\u00e9 \u0001";
        KioskStatus status = new KioskStatus(null, source, false);
        status.frameRates(29.84, Double.NaN, 15.0, 7);
        @SuppressWarnings("unchecked")
        java.util.Map<String, Object> back = (java.util.Map<String, Object>) org.treps.io.Json.read(status.json());
        assertThat(back).containsEntry("source", source).containsEntry("fps", 29.8).containsEntry("fps_asked", 0.0)
                .containsEntry("frames", 7.0).containsEntry("tracking", false).containsEntry("tracking_fps", 0.0);
        assertThat(back.keySet()).containsExactly("state", "updated", "started", "uptime_s", "fps", "fps_asked", "frames", "tracking",
                "motion", "tracking_fps", "source", "tracking_restarts", "visitors_last_hour", "visitors_total", "locked");
        assertThat(new KioskStatus(null, null, false).json()).contains("\"source\": null");
    }
}
