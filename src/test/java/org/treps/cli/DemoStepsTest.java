package org.treps.cli;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.io.PrintWriter;
import java.io.StringWriter;
import org.junit.jupiter.api.Test;

/** The launcher's steps come through TREPS_LAUNCH_STEPS in microseconds; the demo's own are added in order. */
class DemoStepsTest {
    @Test void launcher_steps_come_first_in_seconds_and_the_jvm_start_is_measured_from_the_exec() {
        long launched = System.currentTimeMillis() * 1000 - 250_000;  // the launcher exec'd java 0.25 s ago
        DemoSteps steps = DemoSteps.start("apt=31000 maven=41200000 launched=" + launched);
        steps.done("build");
        assertThat(steps.seconds().keySet()).containsExactly("apt (system packages)", "Maven (build the jar)", "JVM start", "build");
        assertThat(steps.seconds().get("apt (system packages)")).isCloseTo(0.031, within(1e-9));
        assertThat(steps.seconds().get("Maven (build the jar)")).isCloseTo(41.2, within(1e-9));
        assertThat(steps.seconds().get("JVM start")).isBetween(0.25, 5.0);
        StringWriter text = new StringWriter();
        steps.print(new PrintWriter(text));
        assertThat(text.toString()).contains("steps:").containsPattern("Maven \\(build the jar\\) +41\\.20 s").contains("total");
    }

    @Test void without_the_launcher_or_with_a_stray_value_only_the_demo_steps_show() {
        assertThat(DemoSteps.start(null).seconds()).isEmpty();
        assertThat(DemoSteps.start("apt=x maven launched=-5 other=1").seconds()).isEmpty();
    }
}
