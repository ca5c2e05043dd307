package org.treps.robustness;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.treps.cli.Main;

/**
 * A build that runs out of heap prints one line (which command, the heap it had, the setting that gives it more)
 * and exits with {@link Main#OUT_OF_MEMORY}, never a stack trace: a real build of the bundled sample in a child JVM
 * whose 64 MB heap cannot hold its atlas pages.
 */
class OutOfMemoryTest {
    private static final String SAMPLE = Path.of("samples", "astronaut-strokes").toAbsolutePath().toString();

    @Test void a_single_build_in_64_mb_prints_one_line_and_exits_with_the_memory_code(@TempDir Path dir) throws Exception {
        ChildJvm r = ChildJvm.run(64, Main.class.getName(), "build", SAMPLE,
                "--height", dir.resolve("h.png").toString(), "--normal", dir.resolve("n.png").toString());
        assertThat(r.code()).as(r.output()).isEqualTo(Main.OUT_OF_MEMORY);
        assertThat(r.output().lines()).as(r.output()).hasSize(1);
        assertThat(r.output()).startsWith("treps: out of memory: build (in ").contains(" 64 MB Java heap")
                .contains("TREPS_HEAP=128m ./treps build").contains("JAVA_TOOL_OPTIONS=-Xmx128m").doesNotContain("\tat ");
        assertThat(dir.resolve("h.png")).doesNotExist();
    }

    @Test void a_batch_build_in_64_mb_names_the_painting_and_exits_with_the_memory_code(@TempDir Path dir) throws Exception {
        ChildJvm r = ChildJvm.run(64, Main.class.getName(), "build", SAMPLE, "--out-dir", dir.toString(), "--jobs", "1");
        assertThat(r.code()).as(r.output()).isEqualTo(Main.OUT_OF_MEMORY);
        assertThat(r.output()).contains("treps: out of memory: build " + SAMPLE + " (in ").doesNotContain("\tat ")
                .contains("built 0 of 1 paintings");
        try (var files = Files.list(dir)) {
            assertThat(files).isEmpty();
        }
    }
}
