package org.treps.install;

import static org.assertj.core.api.Assertions.assertThat;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Map;
import java.util.concurrent.TimeUnit;
import java.util.stream.Stream;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.MethodOrderer;
import org.junit.jupiter.api.Order;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestMethodOrder;
import org.junit.jupiter.api.io.TempDir;

/**
 * The installed product, as a user gets it: scripts/package.sh makes the .deb and the app-image once (after the jar,
 * so this runs in Failsafe's integration-test phase); the .deb is installed with dpkg, used from a folder far from
 * the source tree with an empty HOME, and removed; the app-image does the same from its unpacked folder. Root only
 * (dpkg -i); CI runs `./treps test` as root.
 */
@TestMethodOrder(MethodOrderer.OrderAnnotation.class)
class PackageIT {
    static final Path REPO = Path.of("").toAbsolutePath();
    static Path deb, tarball;
    static java.nio.channels.FileLock machineLock;
    @TempDir static Path work;

    record Run(int code, String out) {}

    @BeforeAll static void makePackages() throws Exception {
        assumeTrue("root".equals(System.getProperty("user.name")),
                "not root: installing the .deb with dpkg -i needs root (CI runs ./treps test as root)");
        assumeTrue(Files.isExecutable(Path.of("/usr/bin/dpkg-deb")), "no dpkg-deb: not a Debian machine");
        // one machine, one system package: PackageITs of several checkouts take turns (dpkg -i would fail on dpkg's lock)
        machineLock = java.nio.channels.FileChannel.open(Path.of("/tmp/treps-package-it.lock"),
                java.nio.file.StandardOpenOption.CREATE, java.nio.file.StandardOpenOption.WRITE).lock();
        Run made = run(REPO, Map.of(), 600, REPO.resolve("scripts/package.sh").toString());
        assertThat(made.code()).as(made.out()).isZero();
        List<String> lines = made.out().lines().toList();
        deb = Path.of(lines.stream().filter(l -> l.endsWith("_amd64.deb")).findFirst().orElseThrow());
        tarball = Path.of(lines.stream().filter(l -> l.endsWith(".tar.gz")).findFirst().orElseThrow());
        assertThat(deb.getFileName().toString()).startsWith("treps_").endsWith("_amd64.deb");
    }

    @AfterAll static void letOthersIn() throws IOException {
        if (machineLock != null) machineLock.channel().close();
    }

    @Test @Order(1) void the_deb_installs_works_from_anywhere_and_removes_cleanly() throws Exception {
        Run info = run(work, Map.of(), 60, "dpkg-deb", "--field", deb.toString(), "Depends");
        assertThat(info.out()).contains("libosmesa6").contains("libgl1-mesa-dri");
        installDepends(info.out());
        Run installed = run(work, Map.of(), 300, "dpkg", "-i", deb.toString());
        assertThat(installed.code()).as(installed.out()).isZero();
        List<String> owned = run(work, Map.of(), 60, "dpkg", "-L", "treps").out().lines().toList();
        try {
            assertThat(Path.of("/usr/bin/treps")).isSymbolicLink();
            checkProduct(Path.of("/usr/bin/treps"), Path.of("/opt/treps/lib/app/samples/chelsea-strokes"),
                    Path.of("/usr/share/applications/treps.desktop"), Path.of("/usr/share/man/man1"),
                    Path.of("/usr/share/bash-completion/completions/treps"));
            assertThat(installed.out()).doesNotContain("Error in type");
            // the triggers of shared-mime-info and desktop-file-utils took the types in: a double-click opens TRePS
            assertThat(Files.readString(Path.of("/usr/share/mime/globs2")))
                    .contains("application/x-treps-painting:painting.xml").contains("application/x-treps-capture:*.lp");
            assertThat(Files.readString(Path.of("/usr/share/applications/mimeinfo.cache")))
                    .contains("application/x-treps-painting=treps.desktop;").contains("application/x-treps-capture=treps.desktop;");
            assertThat(Path.of("/usr/share/zsh/vendor-completions/_treps")).exists();
            assertThat(Path.of("/usr/share/icons/hicolor/256x256/apps/treps.png")).exists();
            // man-db's trigger indexed the pages: `man treps-build` finds the installed one by name
            assertThat(run(work, Map.of(), 60, "man", "-w", "treps-build").out().trim()).isEqualTo("/usr/share/man/man1/treps-build.1.gz");
        } finally {
            Run removed = run(work, Map.of(), 300, "dpkg", "-r", "treps");
            assertThat(removed.code()).as(removed.out()).isZero();
        }
        List<String> left = new ArrayList<>();
        for (String f : owned) {
            Path p = Path.of(f);
            // the folders it shares with other packages (/usr/share/man/man1...) stay; none of its own files or folders
            if (Files.exists(p, java.nio.file.LinkOption.NOFOLLOW_LINKS) && !(Files.isDirectory(p) && !f.startsWith("/opt/treps"))) left.add(f);
        }
        assertThat(left).as("files dpkg -r left").isEmpty();
        assertThat(Path.of("/opt/treps")).doesNotExist();
    }

    @Test @Order(2) void the_app_image_works_from_its_unpacked_folder() throws Exception {
        Path unpacked = Files.createDirectories(work.resolve("unpacked"));
        Run untar = run(unpacked, Map.of(), 300, "tar", "-xzf", tarball.toString());
        assertThat(untar.code()).as(untar.out()).isZero();
        Path app = unpacked.resolve("treps");
        checkProduct(app.resolve("bin/treps"), app.resolve("lib/app/samples/chelsea-strokes"),
                app.resolve("share/applications/treps.desktop"), app.resolve("share/man/man1"),
                app.resolve("share/bash-completion/completions/treps"));
    }

    /** The package's Depends that this machine lacks, through apt (as `apt install ./treps.deb` would fetch them). */
    private static void installDepends(String depends) throws Exception {
        List<String> missing = new ArrayList<>();
        for (String clause : depends.trim().split(",")) {
            String name = clause.split("\\|")[0].trim().split("[ (]")[0];
            if (!name.isEmpty() && run(work, Map.of(), 60, "dpkg", "-s", name).code() != 0) missing.add(name);
        }
        if (missing.isEmpty()) return;
        List<String> apt = new ArrayList<>(List.of("apt-get", "install", "-y", "-qq"));
        apt.addAll(missing);
        Run got = run(work, Map.of(), 600, apt.toArray(String[]::new));
        assertThat(got.code()).as("installing the package's Depends " + missing + ": " + got.out()).isZero();
    }

    /** The checks both forms share: version, demo, render, desktop entry, man page and bash completion. */
    private static void checkProduct(Path treps, Path sample, Path desktop, Path manFolder, Path completion) throws Exception {
        Path elsewhere = Files.createTempDirectory(work, "elsewhere");
        Path home = Files.createTempDirectory(work, "home");
        // no source tree on the path: a folder of its own, an empty HOME, PATH without the build's tools
        Map<String, String> env = Map.of("HOME", home.toString(), "PATH", "/usr/bin:/bin");
        Run version = run(elsewhere, env, 60, treps.toString(), "--version");
        assertThat(version.code()).as(version.out()).isZero();
        assertThat(version.out().trim()).isEqualTo("TRePS " + System.getProperty("treps.version"));

        Run demo = run(elsewhere, env, 300, treps.toString(), "demo", "--no-view", "--out", "demo");
        assertThat(demo.code()).as(demo.out()).isZero();
        try (Stream<Path> files = Files.list(elsewhere.resolve("demo"))) {
            assertThat(files.map(p -> p.getFileName().toString()).toList())
                    .contains("astronaut-strokes_height.png", "astronaut-strokes_normal_gl.png", "astronaut-strokes_phong.png");
        }
        Run render = run(elsewhere, env, 300, treps.toString(), "render", sample.toString(), "--out", "lit.png");
        assertThat(render.code()).as(render.out()).isZero();
        assertThat(javax.imageio.ImageIO.read(elsewhere.resolve("lit.png").toFile()).getWidth()).isEqualTo(320);
        assertThat(sample.toString()).doesNotStartWith(REPO.toString());

        Run validated = run(elsewhere, env, 60, "desktop-file-validate", desktop.toString());
        assertThat(validated.code()).as("desktop-file-validate: " + validated.out()).isZero();
        assertThat(validated.out()).isEmpty();

        Run man = run(elsewhere, Map.of("MANWIDTH", "100"), 60, "man", "-l", "-P", "cat", manFolder.resolve("treps-build.1.gz").toString());
        assertThat(man.code()).as(man.out()).isZero();
        assertThat(man.out()).contains("treps-build").contains("--chain").contains("EXIT STATUS");

        assertThat(complete(completion, "treps", "ren")).containsExactly("render");
        assertThat(complete(completion, "treps", "build", "--ch")).containsExactly("--chain");
        deleteTree(elsewhere);
    }

    /** What a non-interactive bash offers after sourcing the completion, for the last word of {@code words}. */
    static List<String> complete(Path script, String... words) throws Exception {
        StringBuilder array = new StringBuilder();
        for (String w : words) array.append(" '").append(w).append('\'');
        String line = String.join(" ", words);
        String cmd = "source '" + script + "' 2>/dev/null; COMP_WORDS=(" + array + "); COMP_CWORD=" + (words.length - 1)
                + "; COMP_LINE='" + line + "'; COMP_POINT=" + line.length() + "; _complete_treps 2>/dev/null; printf '%s\\n' \"${COMPREPLY[@]}\"";
        return run(work, Map.of(), 60, "bash", "--norc", "--noprofile", "-c", cmd).out().lines()
                .map(String::trim).filter(s -> !s.isEmpty()).toList();
    }

    static Run run(Path dir, Map<String, String> env, int seconds, String... command) throws IOException, InterruptedException {
        ProcessBuilder pb = new ProcessBuilder(command).directory(dir.toFile()).redirectErrorStream(true);
        if (!env.isEmpty()) {
            String display = System.getenv("DISPLAY");
            pb.environment().clear();
            pb.environment().putAll(env);
            if (display != null) pb.environment().put("DISPLAY", display);
        }
        pb.environment().put("DEBIAN_FRONTEND", "noninteractive");
        Process p = pb.start();
        p.getOutputStream().close();
        // read while it runs: a full pipe would stall the child
        var reader = new java.util.concurrent.CompletableFuture<String>();
        Thread t = new Thread(() -> {
            try {
                reader.complete(new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8));
            } catch (IOException e) {
                reader.completeExceptionally(e);
            }
        }, "package-it-output");
        t.start();
        if (!p.waitFor(seconds, TimeUnit.SECONDS)) {
            p.destroyForcibly();
            throw new AssertionError(String.join(" ", command) + " ran past " + seconds + " s");
        }
        try {
            return new Run(p.exitValue(), reader.get(30, TimeUnit.SECONDS));
        } catch (java.util.concurrent.ExecutionException | java.util.concurrent.TimeoutException e) {
            throw new AssertionError("no output from " + String.join(" ", command), e);
        }
    }

    private static void deleteTree(Path dir) throws IOException {
        try (Stream<Path> all = Files.walk(dir)) {
            for (Path p : all.sorted(Comparator.reverseOrder()).toList()) Files.deleteIfExists(p);
        }
    }
}
