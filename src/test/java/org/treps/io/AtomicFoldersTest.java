package org.treps.io;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.treps.model.BadInputException;

/** A set of files swapped in as one folder: the old set or the new one, never a mix, and nothing else lost. */
class AtomicFoldersTest {
    private static final AtomicFolders.Kind PLANES = new AtomicFolders.Kind("plane set", n -> n.equals("info.txt") || n.matches("p\\d+\\.txt"));

    @TempDir Path dir;

    @Test void a_smaller_set_over_a_larger_one_leaves_no_file_of_the_larger() throws IOException {
        Path out = dir.resolve("set");
        AtomicFolders.write(out, PLANES, set(5, "old"));
        AtomicFolders.write(out, PLANES, set(2, "new"));
        assertThat(contents(out)).isEqualTo(Map.of("info.txt", "new 2", "p0.txt", "new", "p1.txt", "new"));
        assertThat(names(dir)).as("no hidden temp or aside folder is left beside it").containsExactly("set");
    }

    @Test void a_writer_that_fails_half_way_leaves_the_old_set_whole() throws IOException {
        Path out = dir.resolve("set");
        AtomicFolders.write(out, PLANES, set(3, "old"));
        Map<String, String> before = contents(out);
        assertThatThrownBy(() -> AtomicFolders.write(out, PLANES, folder -> {
            Files.writeString(folder.resolve("p0.txt"), "new");
            throw new IOException("disk full");
        })).isInstanceOf(BadInputException.class).hasMessageContaining("disk full").hasMessageContaining("plane set");
        assertThat(contents(out)).isEqualTo(before);
        assertThat(names(dir)).containsExactly("set");
    }

    @Test void files_that_are_not_part_of_the_set_are_kept() throws IOException {
        Path out = Files.createDirectories(dir.resolve("set"));
        Files.writeString(out.resolve("p0.txt"), "old");
        Files.writeString(out.resolve("p7.txt"), "old");
        Path notes = Files.writeString(out.resolve("notes.txt"), "mine");
        Object identity = Files.readAttributes(notes, java.nio.file.attribute.BasicFileAttributes.class).fileKey();
        AtomicFolders.write(out, PLANES, set(1, "new"));
        assertThat(contents(out)).isEqualTo(Map.of("info.txt", "new 1", "p0.txt", "new", "notes.txt", "mine"));
        assertThat(Files.readAttributes(notes, java.nio.file.attribute.BasicFileAttributes.class).fileKey())
                .as("carried over as the same file (a hard link), not a copy").isEqualTo(identity);
    }

    /** A read-only file beside the set (an archived export) is carried over; forcing it to disk must not fail (run as root, the write handle opens anyway). */
    @Test void a_read_only_file_beside_the_set_is_kept() throws IOException {
        Path out = Files.createDirectories(dir.resolve("set"));
        Path kept = Files.writeString(out.resolve("archive.ptm"), "old export");
        Files.setPosixFilePermissions(kept, java.nio.file.attribute.PosixFilePermissions.fromString("r--r--r--"));
        AtomicFolders.write(out, PLANES, set(1, "new"));
        assertThat(contents(out)).containsEntry("archive.ptm", "old export").containsEntry("p0.txt", "new");
    }

    @Test void a_folder_holding_a_subfolder_is_refused_before_the_writer_runs() throws IOException {
        Path out = Files.createDirectories(dir.resolve("set"));
        Files.writeString(out.resolve("p0.txt"), "old");
        Files.createDirectories(out.resolve("holiday"));
        assertThatThrownBy(() -> AtomicFolders.write(out, PLANES, folder -> { throw new AssertionError("the writer ran"); }))
                .isInstanceOf(BadInputException.class).hasMessageContaining("holiday").hasMessageContaining("subfolders");
        assertThat(names(out)).containsExactly("holiday", "p0.txt");
    }

    @Test void a_set_file_named_like_a_file_kept_beside_it_fails_and_keeps_the_old_folder() throws IOException {
        Path out = Files.createDirectories(dir.resolve("set"));
        Files.writeString(out.resolve("notes.txt"), "mine");
        assertThatThrownBy(() -> AtomicFolders.write(out, PLANES, folder -> Files.writeString(folder.resolve("notes.txt"), "clash")))
                .isInstanceOf(BadInputException.class).hasMessageContaining("notes.txt");
        assertThat(contents(out)).isEqualTo(Map.of("notes.txt", "mine"));
    }

    @Test void a_folder_holding_an_input_under_a_name_of_the_set_is_refused() throws IOException {
        Path out = Files.createDirectories(dir.resolve("set"));
        Path input = Files.writeString(out.resolve("p0.txt"), "the input");
        assertThatThrownBy(() -> AtomicFolders.write(out, PLANES, set(1, "new"), input))
                .isInstanceOf(BadInputException.class).hasMessageContaining("holds the input");
        assertThat(Files.readString(input)).isEqualTo("the input");
    }

    @Test void the_folder_itself_as_an_input_is_refused() throws IOException {
        Path out = Files.createDirectories(dir.resolve("painting"));
        assertThatThrownBy(() -> AtomicFolders.write(out, PLANES, set(1, "new"), out))
                .isInstanceOf(BadInputException.class).hasMessageContaining("refusing to overwrite an input");
        assertThat(names(out)).isEmpty();
    }

    @Test void a_leftover_temp_file_of_the_set_does_not_block_the_next_write() throws IOException {
        Path out = Files.createDirectories(dir.resolve("set"));
        Files.writeString(out.resolve(".p3.txt.5f3a.part"), "a crash left this");
        AtomicFolders.write(out, PLANES, set(1, "new"));
        assertThat(contents(out)).isEqualTo(Map.of("info.txt", "new 1", "p0.txt", "new"));
    }

    /** A crash between "old aside" and "new in" leaves no folder under the name: the next write puts the old one back first. */
    @Test void a_set_left_aside_by_a_crash_is_put_back_by_the_next_write() throws IOException {
        Path aside = Files.createDirectories(dir.resolve(".set.1c2d.old"));
        Files.writeString(aside.resolve("p0.txt"), "old");
        Path out = dir.resolve("set");
        assertThatThrownBy(() -> AtomicFolders.write(out, PLANES, folder -> { throw new IOException("killed again"); }))
                .isInstanceOf(BadInputException.class);
        assertThat(contents(out)).isEqualTo(Map.of("p0.txt", "old"));
        assertThat(names(dir)).containsExactly("set");
    }

    @Test void a_file_where_the_folder_should_be_is_refused() throws IOException {
        Path file = Files.writeString(dir.resolve("set"), "x");
        assertThatThrownBy(() -> AtomicFolders.write(file, PLANES, set(1, "new"))).isInstanceOf(BadInputException.class).hasMessageContaining("is a file");
        assertThat(Files.readString(file)).isEqualTo("x");
    }

    /** Renaming the working folder away would leave the process and its shell in a deleted folder. */
    @Test void the_working_folder_is_refused() {
        AtomicFolders.Kind anything = new AtomicFolders.Kind("anything", n -> true);
        // should the check break, the writer's failure still stops the swap: the working folder is never renamed
        assertThatThrownBy(() -> AtomicFolders.write(Path.of(""), anything, folder -> { throw new IOException("the writer ran"); }))
                .isInstanceOf(BadInputException.class).hasMessageContaining("working folder");
    }

    private static AtomicFolders.Writer set(int planes, String text) {
        return folder -> {
            for (int i = 0; i < planes; i++) Files.writeString(folder.resolve("p" + i + ".txt"), text);
            Files.writeString(folder.resolve("info.txt"), text + " " + planes);
        };
    }

    private static Map<String, String> contents(Path folder) throws IOException {
        Map<String, String> m = new TreeMap<>();
        for (String n : names(folder)) m.put(n, Files.readString(folder.resolve(n)));
        return m;
    }

    private static List<String> names(Path folder) throws IOException {
        try (Stream<Path> files = Files.list(folder)) {
            return files.map(p -> p.getFileName().toString()).sorted().toList();
        }
    }
}
