package org.treps.io;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

class FolderPathsTest {
    @TempDir Path dir;

    @ParameterizedTest
    @ValueSource(strings = {"strokes-0.png", "pages/strokes-0.png", "./strokes-0.png", "a..b.png"})
    void namesInsideTheFolderResolve(String name) {
        Path folder = dir.resolve("p");
        Path resolved = FolderPaths.resolveInside(folder, name);
        assertThat(resolved.startsWith(folder)).as("%s lies in %s", resolved, folder).isTrue();
    }

    @ParameterizedTest
    @ValueSource(strings = {"", " ", "../x.png", "..", "a/../../x.png", "pages/../x.png", "/etc/passwd", "C:x.png", "c:\\x.png", "..\\x.png", "x\0.png"})
    void escapingOrEmptyNamesAreRefused(String name) {
        // '..' is refused even where it would stay inside: names in a painting have no reason to climb
        assertThatThrownBy(() -> FolderPaths.resolveInside(dir, name)).isInstanceOf(FolderPaths.UnsafeNameException.class);
    }

    @Test void aLinkedFolderInsideIsFollowedAndChecked() throws Exception {
        Path folder = Files.createDirectories(dir.resolve("p"));
        Path outside = Files.createDirectories(dir.resolve("elsewhere"));
        Files.writeString(outside.resolve("x.png"), "x");
        Files.createSymbolicLink(folder.resolve("sub"), outside);
        assertThatThrownBy(() -> FolderPaths.resolveInside(folder, "sub/x.png"))
                .isInstanceOf(FolderPaths.UnsafeNameException.class).hasMessageContaining("outside the painting folder");
    }
}
