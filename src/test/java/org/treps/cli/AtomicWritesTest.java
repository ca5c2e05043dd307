package org.treps.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFilePermission;
import java.util.Set;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.treps.model.CameraSettings;
import org.treps.track.CameraSettingsFile;

/** The camera settings file and track's CSV go through AtomicFiles: usual permissions, nothing left beside them. */
class AtomicWritesTest {
    @TempDir Path dir;

    private Set<PosixFilePermission> usual() throws Exception {
        return Files.getPosixFilePermissions(Files.createFile(dir.resolve("usual")));
    }

    private String[] namesIn(Path folder) throws Exception {
        try (Stream<Path> files = Files.list(folder)) {
            return files.map(p -> p.getFileName().toString()).sorted().toArray(String[]::new);
        }
    }

    @Test void cameraSettingsAreWrittenWithTheUsersPermissionsAndNoTempFileLeft() throws Exception {
        Path file = dir.resolve("conf/camera.properties");
        CameraSettings s = CameraSettings.defaults().withThreshold(7);
        CameraSettingsFile.save(s, file);
        CameraSettingsFile.save(s.withThreshold(8), file);
        assertThat(CameraSettingsFile.load(file).threshold()).isEqualTo(8);
        assertThat(namesIn(file.getParent())).containsExactly("camera.properties");
        assertThat(Files.getPosixFilePermissions(file)).isEqualTo(usual());
    }

    @Test void trackWritesItsCsvAtomically() throws Exception {
        Path replay = Path.of(getClass().getResource("/track/still/truth.csv").toURI()).getParent();
        Path out = dir.resolve("csv/still.csv");
        PrintStream saved = System.err;
        int code;
        try {
            System.setErr(new PrintStream(java.io.OutputStream.nullOutputStream()));
            code = Main.run("track", "--replay", replay.toString(), "--detector", "lbp", "--csv", out.toString(),
                    "--settings", dir.resolve("none.properties").toString());
        } finally {
            System.setErr(saved);
        }
        assertThat(code).isEqualTo(Main.OK);
        assertThat(Files.readAllLines(out)).hasSizeGreaterThan(10).first().asString().startsWith("frame");
        assertThat(namesIn(out.getParent())).containsExactly("still.csv");
        assertThat(Files.getPosixFilePermissions(out)).isEqualTo(usual());
    }
}
