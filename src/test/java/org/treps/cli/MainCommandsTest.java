package org.treps.cli;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;

/**
 * Main hands picocli only the command a line starts with; every other line (usage, help COMMAND, a typo)
 * still sees all of them.
 */
class MainCommandsTest {
    @Test void usage_lists_every_command_in_order() {
        Cli r = Cli.run("--help");
        assertThat(r.code()).isEqualTo(Main.OK);
        int last = -1;
        for (String name : Main.COMMANDS) {
            int at = r.out().indexOf("\n  " + name + " ");
            assertThat(at).as(name + " in the usage: " + r.out()).isGreaterThan(last);
            last = at;
        }
    }

    @Test void the_detector_help_of_view_kiosk_and_track_names_every_detector_and_the_real_default() {
        String truth = org.treps.model.CameraSettings.DETECTOR.defaultValue().cliName();
        assertThat(DetectorNames.DEFAULT).as("the constant the help shows").isEqualTo(truth);
        for (String command : new String[] {"view", "kiosk", "track"}) {
            Cli r = Cli.run(command, "--help");
            String help = r.out().replaceAll("\\s+", " ");
            assertThat(help).as(command).contains("else " + truth + ")");
            for (org.treps.model.CameraSettings.Detector d : org.treps.model.CameraSettings.Detector.values())
                assertThat(help).as(command + " lists " + d).contains(d.cliName());
        }
    }

    @Test void help_names_any_command() {
        Cli r = Cli.run("help", "build");
        assertThat(r.code()).as(r.toString()).isEqualTo(Main.OK);
        assertThat(r.out()).startsWith("Usage: treps build ");
    }

    @Test void a_command_alone_answers_its_help_and_a_typo_gets_a_suggestion() {
        Cli build = Cli.run("build", "--help");
        assertThat(build.code()).isEqualTo(Main.OK);
        assertThat(build.out()).startsWith("Usage: treps build ").contains("--chain");
        Cli typo = Cli.run("bild", "x");
        assertThat(typo.code()).isEqualTo(Main.USAGE);
        assertThat(typo.err()).contains("Did you mean: treps build?");
    }

    @Test void every_command_answers_version_with_the_programs() {
        for (String name : Main.COMMANDS) {
            if (name.equals("help")) continue;
            Cli r = Cli.run(name, "--version");
            assertThat(r.code()).as(name).isEqualTo(Main.OK);
            assertThat(r.out().trim()).as(name + " --version").isEqualTo(org.treps.model.TrepsVersion.line()).startsWith("TRePS 0.1.0");
        }
    }
}
