package org.treps.robustness;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.treps.io.maps.HeightMapFiles;
import org.treps.model.HeightMap;

/**
 * Kills a JVM in the middle of an export (once its temporary .part file exists): the previous file at the target
 * path must be intact, and nothing partial may sit under the final name. Then an export that is left alone replaces it.
 */
class NoDataLossTest {
    private static final int SIDE = 4000;
    @TempDir Path dir;

    @ParameterizedTest
    @ValueSource(strings = {"height", "normal"})
    void killing_the_jvm_mid_export_keeps_the_previous_file(String kind) throws Exception {
        Path target = dir.resolve(kind + ".png");
        HeightMapFiles.write(new HeightMap(64, 48), target, 8);
        byte[] previous = Files.readAllBytes(target);

        Process child = ChildJvm.start(1024, ExportChild.class.getName(), kind, target.toString(), Integer.toString(SIDE))
                .redirectErrorStream(true).redirectOutput(dir.resolve("child.log").toFile()).start();
        // kill once the temp file holds some of the image: the export is then under way, not merely started
        Path part = null;
        long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(60);
        while (child.isAlive() && System.nanoTime() < deadline) {
            part = partFile(target);
            if (part != null && size(part) >= 64 << 10) break;
            Thread.sleep(2);
        }
        child.destroyForcibly();
        assertThat(child.waitFor(30, TimeUnit.SECONDS)).isTrue();
        assertThat(part).as("the child was killed while its .part file existed; log: " + Files.readString(dir.resolve("child.log"))).isNotNull();
        assertThat(Files.readString(dir.resolve("child.log"))).doesNotContain("exported");

        assertThat(Files.readAllBytes(target)).as("the previous file is untouched").isEqualTo(previous);
        try (var files = Files.list(dir)) {
            List<String> names = files.map(p -> p.getFileName().toString()).toList();
            assertThat(names).as("only the old file, the log and at most the hidden temp file").allMatch(
                    n -> n.equals(kind + ".png") || n.equals("child.log") || (n.startsWith("." + kind + ".png.") && n.endsWith(".part")));
        }

        ChildJvm done = ChildJvm.run(1024, ExportChild.class.getName(), kind, target.toString(), "300");
        assertThat(done.output()).contains("exported");
        assertThat(Files.readAllBytes(target)).isNotEqualTo(previous);
    }

    private static long size(Path p) {
        try {
            return Files.size(p);
        } catch (java.io.IOException gone) {
            return 0;
        }
    }

    private static Path partFile(Path target) throws java.io.IOException {
        try (var files = Files.list(target.getParent())) {
            return files.filter(p -> p.getFileName().toString().startsWith("." + target.getFileName() + ".")
                    && p.getFileName().toString().endsWith(".part")).findFirst().orElse(null);
        }
    }
}
