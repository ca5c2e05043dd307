package org.treps.io;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * A generated painting of 100,000 strokes (1,000,000 with -Pheavy) read end to end by a child JVM
 * whose heap is capped at 256 MB: the reader must stream, never hold the strokes.
 */
class LargeStrokeFileTest {
    private static final int SAMPLE = 997;

    @TempDir Path dir;

    @Test void hundredThousandStrokesReadInA256MbHeap() throws Exception {
        readInChildJvm(100_000);
    }

    @Test void millionStrokesReadInA256MbHeap() throws Exception {
        org.junit.jupiter.api.Assumptions.assumeTrue(Boolean.getBoolean("treps.test.heavy"), "heavy stress variant (-Pheavy)");
        readInChildJvm(1_000_000);
    }

    private void readInChildJvm(int count) throws Exception {
        Path folder = dir.resolve("big");
        GeneratedStrokePainting.Expected expected = GeneratedStrokePainting.write(folder, count, SAMPLE);

        List<String> lines = runChild(folder);
        // the child's timings and peak heap, kept for docs/performance.md
        Files.write(Files.createDirectories(Path.of("target")).resolve("large-stroke-file-" + count + ".txt"), lines);

        Map<String, String> values = new HashMap<>();
        List<String> images = new ArrayList<>();
        for (String l : lines) {
            if (l.startsWith("image ")) images.add(l);
            else values.put(l.substring(0, l.indexOf(' ')), l.substring(l.indexOf(' ') + 1));
        }
        assertThat(values.get("declared")).isEqualTo(Integer.toString(count));
        assertThat(values.get("count")).isEqualTo(Integer.toString(count));
        assertThat(values.get("smooth")).isEqualTo(Integer.toString(expected.smooth));
        assertThat(values.get("points")).isEqualTo(Long.toString(expected.points));
        assertThat(images).containsExactlyElementsOf(expected.images);
        assertThat(Long.parseLong(values.get("maxHeap"))).isLessThanOrEqualTo(256L << 20);
    }

    private static List<String> runChild(Path folder) throws IOException, InterruptedException {
        Path java = Path.of(System.getProperty("java.home"), "bin", "java");
        ProcessBuilder pb = new ProcessBuilder(java.toString(), "-Xmx256m", "-Djava.awt.headless=true",
                "-cp", System.getProperty("java.class.path"), BoundedHeapRead.class.getName(), folder.toString(), Integer.toString(SAMPLE));
        Path err = Files.createTempFile(folder.getParent(), "child", ".err");
        pb.redirectError(err.toFile());
        Process child = pb.start();
        byte[] out = child.getInputStream().readAllBytes();
        if (!child.waitFor(5, TimeUnit.MINUTES)) {
            child.destroyForcibly();
            throw new AssertionError("the child JVM did not finish in 5 minutes");
        }
        assertThat(child.exitValue()).as("child JVM exit code; stderr: %s", Files.readString(err)).isZero();
        return new String(out, StandardCharsets.UTF_8).lines().toList();
    }
}
