package org.treps.robustness;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardWatchEventKinds;
import java.nio.file.WatchEvent;
import java.nio.file.WatchKey;
import java.nio.file.WatchService;
import java.util.Map;
import java.util.TreeMap;
import java.util.concurrent.TimeUnit;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.treps.cli.Main;

/**
 * Kills a JVM in the middle of each multi-file export, once a first file of the new set is complete: the earlier set
 * must still be whole (every file as it was, none added or removed), and a later export that is left alone replaces
 * it. Writing the files one by one into the folder fails this: the first plane or atlas page is already the new one.
 */
class NoHalfWrittenFolderTest {
    @TempDir Path dir;

    @Test void killing_a_relight_export_keeps_the_earlier_folder_whole() throws Exception {
        Path target = dir.resolve("relight");
        RelightExportChild.write(target, 24, 1);
        Map<String, byte[]> before = contents(target);

        Process child = ChildJvm.start(1024, RelightExportChild.class.getName(), target.toString(), "1024")
                .redirectErrorStream(true).redirectOutput(dir.resolve("child.log").toFile()).start();
        // plane_1 under way means plane_0 of the new set is complete
        killWhenSeen(child, target, "plane_1.jpg");

        assertWhole(target, before);
        ChildJvm done = ChildJvm.run(512, RelightExportChild.class.getName(), target.toString(), "32");
        assertThat(done.output()).contains("exported");
        assertThat(contents(target).keySet()).isEqualTo(before.keySet());
        assertThat(contents(target).get("info.json")).isNotEqualTo(before.get("info.json"));
    }

    @Test void killing_paint_keeps_the_earlier_painting_whole() throws Exception {
        Path target = dir.resolve("painted");
        Path photo = Path.of("samples", "photos", "coffee.jpg").toAbsolutePath();
        ChildJvm first = ChildJvm.run(512, Main.class.getName(), "paint", photo.toString(), target.toString(), "--width", "48", "--strokes", "40");
        assertThat(first.code()).as(first.output()).isZero();
        Map<String, byte[]> before = contents(target);

        Process child = ChildJvm.start(1024, Main.class.getName(), "paint", photo.toString(), target.toString(), "--width", "1024", "--seed", "3")
                .redirectErrorStream(true).redirectOutput(dir.resolve("child.log").toFile()).start();
        // the colour image is written after the atlas pages and before painting.xml is finished
        killWhenSeen(child, target, "painting.png");

        assertWhole(target, before);
        ChildJvm done = ChildJvm.run(512, Main.class.getName(), "paint", photo.toString(), target.toString(), "--width", "48", "--strokes", "60");
        assertThat(done.code()).as(done.output()).isZero();
        assertThat(contents(target).get("painting.xml")).isNotEqualTo(before.get("painting.xml"));
    }

    /**
     * Waits until a file whose name holds {@code marker} exists under the test folder other than the earlier set's own
     * (a temp file or folder of the new export), then kills the child.
     */
    private void killWhenSeen(Process child, Path target, String marker) throws Exception {
        Path own = target.resolve(marker);
        boolean seen = false;
        long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(120);
        try (WatchService watch = dir.getFileSystem().newWatchService()) {
            watchTree(watch, dir);
            while (child.isAlive() && System.nanoTime() < deadline && !(seen = newFileNamed(marker, own))) {
                // woken by a file or folder created anywhere in the test folder; the time-out only rechecks the child
                WatchKey key = watch.poll(100, TimeUnit.MILLISECONDS);
                if (key == null) continue;
                for (WatchEvent<?> e : key.pollEvents())
                    if (e.context() instanceof Path name && Files.isDirectory(((Path) key.watchable()).resolve(name)))
                        watchTree(watch, ((Path) key.watchable()).resolve(name));
                key.reset();
            }
        }
        child.destroyForcibly();
        assertThat(child.waitFor(30, TimeUnit.SECONDS)).isTrue();
        String log = Files.readString(dir.resolve("child.log"));
        assertThat(seen).as("the child was killed mid-export; log: " + log).isTrue();
        assertThat(log).doesNotContain("exported").doesNotContain("atlas page");
    }

    private static void watchTree(WatchService watch, Path folder) {
        try (Stream<Path> folders = Files.walk(folder)) {
            for (Path f : folders.filter(Files::isDirectory).toList()) f.register(watch, StandardWatchEventKinds.ENTRY_CREATE);
        } catch (IOException | java.io.UncheckedIOException gone) {
            // a temp folder renamed or removed meanwhile: nothing to watch there
        }
    }

    private boolean newFileNamed(String marker, Path own) throws IOException {
        try (Stream<Path> files = Files.walk(dir)) {
            return files.anyMatch(p -> p.getFileName().toString().contains(marker) && !p.equals(own));
        } catch (java.io.UncheckedIOException gone) {
            return false;   // a temp file vanished during the walk: look again
        }
    }

    private static void assertWhole(Path target, Map<String, byte[]> before) throws IOException {
        Map<String, byte[]> after = contents(target);
        assertThat(after.keySet()).as("the same files").isEqualTo(before.keySet());
        for (String name : before.keySet()) assertThat(after.get(name)).as(name + " untouched").isEqualTo(before.get(name));
    }

    /** Every file in the folder by name; a temp file a killed write left inside it counts too. */
    private static Map<String, byte[]> contents(Path folder) throws IOException {
        Map<String, byte[]> m = new TreeMap<>();
        try (Stream<Path> files = Files.list(folder)) {
            for (Path p : files.toList()) m.put(p.getFileName().toString(), Files.readAllBytes(p));
        }
        return m;
    }
}
