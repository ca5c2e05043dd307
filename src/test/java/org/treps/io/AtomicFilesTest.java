package org.treps.io;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.treps.model.BadInputException;

class AtomicFilesTest {
    @TempDir Path dir;

    @Test void written_file_gets_the_same_permissions_as_any_new_file_in_the_folder() throws IOException {
        Path target = dir.resolve("out.txt");
        AtomicFiles.write(target, temp -> Files.writeString(temp, "hello"));
        Path plain = Files.createFile(dir.resolve("plain.txt"));
        assertThat(Files.readString(target)).isEqualTo("hello");
        assertThat(Files.getPosixFilePermissions(target)).isEqualTo(Files.getPosixFilePermissions(plain));
    }

    @Test void failed_write_keeps_the_previous_file_and_leaves_no_temp_file() throws IOException {
        Path target = dir.resolve("out.txt");
        Files.writeString(target, "previous");
        assertThatThrownBy(() -> AtomicFiles.write(target, temp -> {
            Files.writeString(temp, "half");
            throw new IOException("disk full");
        })).isInstanceOf(BadInputException.class).hasMessageContaining("disk full");
        assertThat(Files.readString(target, StandardCharsets.UTF_8)).isEqualTo("previous");
        try (Stream<Path> files = Files.list(dir)) {
            assertThat(files).containsExactly(target);
        }
    }

    @Test void refuses_to_write_over_an_input() throws IOException {
        Path input = Files.writeString(dir.resolve("in.png"), "input");
        assertThatThrownBy(() -> AtomicFiles.write(dir.resolve("./in.png"), temp -> Files.writeString(temp, "x"), input))
                .isInstanceOf(BadInputException.class).hasMessageContaining("refusing to overwrite an input");
        assertThat(Files.readString(input)).isEqualTo("input");
    }
}
