package org.treps.cli;

import static org.assertj.core.api.Assertions.assertThat;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.LocalDate;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import picocli.CommandLine;
import picocli.CommandLine.Model.OptionSpec;

/** The completion scripts and man pages the build writes, checked by the programs that read them: bash and man. */
class ShellFilesTest {
    @TempDir static Path out;

    @BeforeAll static void write() {
        ShellFiles.write(out, LocalDate.of(2026, 12, 24));
    }

    /** What bash's programmable completion offers for the words, the last one being completed. */
    static List<String> complete(Path script, String... words) throws IOException, InterruptedException {
        StringBuilder array = new StringBuilder();
        for (String w : words) array.append(" '").append(w).append('\'');
        String line = String.join(" ", words);
        String cmd = "source '" + script + "' 2>/dev/null; COMP_WORDS=(" + array + "); COMP_CWORD=" + (words.length - 1)
                + "; COMP_LINE='" + line + "'; COMP_POINT=" + line.length() + "; _complete_treps 2>/dev/null; printf '%s\\n' \"${COMPREPLY[@]}\"";
        Process p = new ProcessBuilder("bash", "--norc", "--noprofile", "-c", cmd).redirectErrorStream(true).start();
        String text = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
        assertThat(p.waitFor(30, TimeUnit.SECONDS)).isTrue();
        return text.lines().map(String::trim).filter(s -> !s.isEmpty()).toList();
    }

    @Test void bash_completes_commands_and_options() throws Exception {
        Path bash = out.resolve("bash/treps");
        assertThat(complete(bash, "treps", "ren")).containsExactly("render");
        assertThat(complete(bash, "treps", "build", "--ch")).containsExactly("--chain");
        assertThat(complete(bash, "treps", "build", "--chain", "")).contains("standard", "simple", "fast", "complex");
    }

    /** zsh finds _treps on its fpath and completes a TAB with it, as in a person's terminal (a pseudo-terminal here). */
    @Test void zsh_completes_a_tab_from_its_fpath() throws Exception {
        assumeTrue(Files.isExecutable(Path.of("/usr/bin/zsh")), "zsh is not installed (./treps test installs it)");
        Path home = Files.createDirectories(out.resolve("zsh-home"));
        Path script = Path.of("src/test/resources/shell/zsh-tab.zsh").toAbsolutePath();
        ProcessBuilder pb = new ProcessBuilder("zsh", "-f", script.toString(), out.resolve("zsh").toString()).redirectErrorStream(true);
        pb.environment().put("HOME", home.toString());
        Process p = pb.start();
        p.getOutputStream().close();
        var text = new java.util.concurrent.CompletableFuture<String>();
        new Thread(() -> {
            try {
                text.complete(new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8));
            } catch (IOException e) {
                text.completeExceptionally(e);
            }
        }, "zsh-output").start();
        boolean ended = p.waitFor(60, TimeUnit.SECONDS);
        if (!ended) p.destroyForcibly();
        assertThat(ended).as("zsh's TAB completed within a minute").isTrue();
        assertThat(text.get(10, TimeUnit.SECONDS)).contains("ok-render").contains("ok-chain");
    }

    @Test void every_option_of_every_command_is_in_the_completion_and_its_man_page() throws IOException {
        String bash = Files.readString(out.resolve("bash/treps"));
        String zsh = Files.readString(out.resolve("zsh/_treps"));
        assertThat(zsh).startsWith("#compdef treps\n").contains(bash.substring(0, 200)).contains("_bash_complete -F _complete_treps");
        CommandLine cl = Main.commandLine(new Main(), Main.COMMANDS);
        cl.getSubcommands().forEach((name, sub) -> {
            if (name.equals("help")) return;
            assertThat(bash).as(name).contains("function _picocli_treps_" + name + "()");
            String page;
            try {
                page = Files.readString(out.resolve("man/man1/treps-" + name + ".1"));
            } catch (IOException e) {
                throw new AssertionError("no man page for " + name, e);
            }
            for (OptionSpec o : sub.getCommandSpec().options()) {
                if (o.hidden()) continue;
                assertThat(bash).as(name + " " + o.longestName()).contains(o.longestName());
                assertThat(page).as("treps-" + name + ".1 " + o.longestName()).contains("\\fB" + ManPages.text(o.longestName()) + "\\fR");
            }
        });
    }

    @Test void man_renders_every_page_without_warnings() throws Exception {
        assumeTrue(Files.isExecutable(Path.of("/usr/bin/man")), "man is not installed (./treps test installs man-db)");
        try (var pages = Files.list(out.resolve("man/man1"))) {
            for (Path page : pages.toList()) {
                Process p = new ProcessBuilder("man", "--warnings", "-l", "-P", "cat", page.toString())
                        .redirectErrorStream(true).start();
                p.getOutputStream().close();
                String text = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
                assertThat(p.waitFor(30, TimeUnit.SECONDS)).isTrue();
                assertThat(p.exitValue()).as(page + ": " + text).isZero();
                String name = page.getFileName().toString().replace(".1", "");
                assertThat(text).as(page.toString()).contains("NAME").contains(name).contains("SYNOPSIS").contains("EXIT STATUS")
                        .doesNotContain("warning");
            }
        }
    }

    @Test void the_version_comes_from_the_pom() {
        assertThat(Cli.run("--version").out().trim()).isEqualTo("TRePS " + System.getProperty("treps.version")).doesNotContain("unknown");
    }
}
