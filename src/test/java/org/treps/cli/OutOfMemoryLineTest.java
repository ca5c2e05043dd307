package org.treps.cli;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;

/** The out-of-memory line's advice: twice the heap in -Xmx units, capped by the machine, and none where no heap helps. */
class OutOfMemoryLineTest {
    private static final long MB = 1024L * 1024, GB = 1024 * MB;

    @Test void the_advice_is_twice_the_heap_rounded_up_to_a_power_of_two() {
        assertThat(OutOfMemory.xmx(OutOfMemory.suggestion(64 * MB, 0))).isEqualTo("128m");
        assertThat(OutOfMemory.xmx(OutOfMemory.suggestion(61 * MB, 0))).isEqualTo("128m");   // a collector that keeps a survivor space back
        assertThat(OutOfMemory.xmx(OutOfMemory.suggestion(3 * GB / 2, 0))).isEqualTo("4g");
        assertThat(OutOfMemory.xmx(OutOfMemory.suggestion(4 * GB, 24 * GB))).isEqualTo("8g");
    }

    @Test void the_advice_stays_within_three_quarters_of_the_machine() {
        assertThat(OutOfMemory.xmx(OutOfMemory.suggestion(12 * GB, 20 * GB))).isEqualTo("15g");
        String full = OutOfMemory.line("build", new OutOfMemoryError("Java heap space"), 18 * GB, 24 * GB);
        assertThat(full).contains("18.0 GB Java heap").contains("3/4 of this machine's 24.0 GB").doesNotContain("-Xmx");
    }

    @Test void the_line_names_the_command_the_heap_and_where_it_ran_out() {
        OutOfMemoryError e = new OutOfMemoryError("Java heap space");
        e.setStackTrace(new StackTraceElement[] {
                new StackTraceElement("org.treps.io.PngDecoder", "toArgb", "PngDecoder.java", 1),
                new StackTraceElement("org.treps.cli.BuildCommand", "call", "BuildCommand.java", 1)});
        String line = OutOfMemory.line("build", e, 64 * MB, 24 * GB);
        assertThat(line).isEqualTo("treps: out of memory: build (in io.PngDecoder.toArgb) ran out of its 64 MB Java heap;"
                + " give it more: TREPS_HEAP=128m ./treps build ..., or JAVA_TOOL_OPTIONS=-Xmx128m for java -jar");
    }

    @Test void an_array_beyond_javas_limit_gets_no_heap_advice() {
        String line = OutOfMemory.line("mesh", new OutOfMemoryError("Requested array size exceeds VM limit"), 64 * MB, 24 * GB);
        assertThat(line).startsWith("treps: out of memory: mesh").contains("too large").doesNotContain("TREPS_HEAP");
    }

    @Test void a_wrapped_error_is_found_and_reported_with_the_memory_code() {
        var err = new java.io.StringWriter();
        int code = Main.report(new IllegalStateException(new java.util.concurrent.ExecutionException(new OutOfMemoryError("Java heap space"))),
                false, new java.io.PrintWriter(err), "render");
        assertThat(code).isEqualTo(Main.OUT_OF_MEMORY);
        assertThat(err.toString()).startsWith("treps: out of memory: render ran out of its ").hasLineCount(1);
    }
}
