package org.treps.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import org.junit.jupiter.api.Test;

/** {@code kiosk --room-light}: on or off, anything else one line and exit 3 before the kiosk starts anything. */
class RoomLightOptionTest {
    @Test void aValueOtherThanOnOrOffIsOneLineAndExitCode3() {
        PrintStream oldErr = System.err;
        ByteArrayOutputStream err = new ByteArrayOutputStream();
        System.setErr(new PrintStream(err, true, StandardCharsets.UTF_8));
        int code;
        try {
            code = Main.run("kiosk", "--room-light", "maybe", "--colour", "no-colour.png", "--normal", "no-normal.png");
        } finally {
            System.setErr(oldErr);
        }
        String said = err.toString(StandardCharsets.UTF_8).strip();
        assertThat(code).as(said).isEqualTo(3);
        assertThat(said).isEqualTo("treps: --room-light maybe is not on or off");
    }

    @Test void onAndOffInAnyCase() {
        assertThat(KioskCommand.onOff("--room-light", "ON")).isTrue();
        assertThat(KioskCommand.onOff("--room-light", " off")).isFalse();
    }
}
