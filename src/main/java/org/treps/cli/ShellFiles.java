package org.treps.cli;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.LocalDate;
import java.util.Map;
import org.treps.io.AtomicFiles;
import picocli.AutoComplete;
import picocli.CommandLine;

/**
 * Writes what a shell and man read, from the same command model the parser uses: bash completion (picocli's
 * AutoComplete), zsh completion (the same functions through zsh's bashcompinit) and the man pages. The build runs
 * it (pom.xml, execution shell-files) into target/shell; the package installs those files.
 * <p>Usage: {@code ShellFiles OUT_FOLDER [DATE]} (DATE, yyyy-mm-dd, goes on the man pages; default today).
 */
public final class ShellFiles {
    private ShellFiles() {}

    public static void main(String[] args) {
        if (args.length < 1 || args.length > 2) {
            System.err.println("usage: ShellFiles OUT_FOLDER [yyyy-mm-dd]");
            System.exit(Main.USAGE);
        }
        write(Path.of(args[0]), args.length == 2 ? LocalDate.parse(args[1]) : LocalDate.now());
    }

    /** bash/treps, zsh/_treps, man/man1/treps.1 and man/man1/treps-COMMAND.1 under {@code out}. */
    public static void write(Path out, LocalDate date) {
        CommandLine cl = Main.commandLine(new Main(), Main.COMMANDS);
        String bash = AutoComplete.bash("treps", cl);
        put(out.resolve("bash").resolve("treps"), bash);
        put(out.resolve("zsh").resolve("_treps"), zsh(bash));
        Path man = out.resolve("man").resolve("man1");
        put(man.resolve("treps.1"), ManPages.top(cl, date));
        for (Map.Entry<String, CommandLine> e : cl.getSubcommands().entrySet())
            if (!e.getKey().equals("help")) put(man.resolve("treps-" + e.getKey() + ".1"), ManPages.command(e.getKey(), e.getValue(), cl, date));
    }

    /**
     * A file for zsh's fpath: autoloaded as the function _treps on the first TAB, it defines the bash functions
     * (picocli's script runs bashcompinit under zsh) and completes the line it was called for; sourced, it
     * registers itself like the bash script.
     */
    static String zsh(String bash) {
        return "#compdef treps\n"
                + "# zsh completion for treps: picocli's bash completion through bashcompinit (generated; do not edit)\n"
                // picocli aliases compopt to complete, but an autoloaded file is parsed whole before that alias exists, so
                // its functions called a compopt zsh does not have; it only tunes bash's display (-o filenames)
                + "(( $+functions[compopt] )) || compopt() { return 0; }\n"
                + bash
                + "\nif [[ \"${zsh_eval_context[-1]:-}\" == loadautofunc ]]; then\n"
                + "  _bash_complete -F _complete_treps \"$@\"\n"
                + "fi\n";
    }

    private static void put(Path file, String text) {
        AtomicFiles.write(file, temp -> Files.writeString(temp, text, StandardCharsets.UTF_8));
    }
}
