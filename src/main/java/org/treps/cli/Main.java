package org.treps.cli;

import java.io.PrintWriter;
import java.util.List;
import org.treps.model.BadInputException;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

/** The {@code treps} command: one subcommand per job, shared error handling and exit codes. */
@Command(name = "treps",
        mixinStandardHelpOptions = true,
        versionProvider = Main.Version.class,
        description = "Thick Realistic Paint Surfaces: impasto height and normal maps from paintings, lit in 3D.")
// the subcommands are added in run(): the one named alone when the line starts with its name
public final class Main implements Runnable {
    /** The one version string (the jar's manifest, filled by Maven from the pom). */
    static final class Version implements CommandLine.IVersionProvider {
        @Override public String[] getVersion() { return new String[] {org.treps.model.TrepsVersion.line()}; }
    }

    /** Exit codes of the CLI conventions (docs/cli.md). */
    public static final int OK = 0, INTERNAL_ERROR = 1, USAGE = 2, BAD_INPUT = 3, OUT_OF_MEMORY = 4;

    @Option(names = "--debug", scope = CommandLine.ScopeType.INHERIT,
            description = "Print stack traces of errors (otherwise one line on stderr).")
    boolean debug;

    @Option(names = "--quiet", scope = CommandLine.ScopeType.INHERIT,
            description = "Print nothing but errors: no output, no progress bar; the exit code says how it went.")
    boolean quiet;

    @Option(names = "--verbose", scope = CommandLine.ScopeType.INHERIT,
            description = "Also print TRePS's log lines on stderr, with the version, Java runtime, heap and folders of the run.")
    boolean verbose;

    @CommandLine.Spec CommandLine.Model.CommandSpec spec;

    @Override public void run() {
        // no command: a designer at a desktop gets the window, a terminal on a server gets the usage;
        // the test run sets treps.noGui so a CLI test under Xvfb never waits on a window
        if (org.treps.ui.TrepsGui.displayAvailable() && !Boolean.getBoolean("treps.noGui")) {
            spec.commandLine().execute("gui");
            return;
        }
        spec.commandLine().usage(spec.commandLine().getOut());
    }

    /** Every subcommand's name, in the order the usage lists them. */
    static final List<String> COMMANDS = List.of("demo", "info", "paint", "build", "mesh", "render", "rti", "web", "view", "kiosk",
            "track", "record", "gui", "capture", "help");

    /**
     * A new instance of the subcommand {@code name}. A switch, not a map of constructor references: the
     * JDK 25 AOT cache dump crashed on a lambda that names a picocli class (pre-Java-6 class files,
     * which the cache cannot hold).
     */
    static Object command(String name) {
        return switch (name) {
            case "demo" -> new DemoCommand();
            case "info" -> new InfoCommand();
            case "paint" -> new PaintCommand();
            case "build" -> new BuildCommand();
            case "mesh" -> new MeshCommand();
            case "render" -> new RenderCommand();
            case "rti" -> new RtiCommand();
            case "web" -> new WebCommand();
            case "view" -> new ViewCommand();
            case "kiosk" -> new KioskCommand();
            case "track" -> new TrackCommand();
            case "record" -> new RecordCommand();
            case "gui" -> new GuiCommand();
            case "capture" -> new CaptureCommand();
            case "help" -> new CommandLine.HelpCommand();
            default -> throw new IllegalArgumentException("no command " + name);
        };
    }

    public static void main(String[] args) {
        // an OutOfMemoryError on a thread of its own (a viewer's, a writer's) would print the JVM's stack trace and
        // leave the command running without it: one line and the command's exit code instead. The GUI installs its
        // own handler (a dialog and the log). Only here, not in run(): a test's JVM must not exit.
        String command = commandOf(args);
        Thread.setDefaultUncaughtExceptionHandler((thread, e) -> {
            OutOfMemoryError oom = OutOfMemory.find(e);
            if (oom == null) {
                System.err.print("Exception in thread \"" + thread.getName() + "\" ");
                e.printStackTrace();
                return;
            }
            System.err.println(OutOfMemory.line(command, oom));
            System.err.flush();
            System.exit(OUT_OF_MEMORY);
        });
        System.exit(run(args));
    }

    /** The command a line runs, for messages: its first word when that names one, else "treps". */
    static String commandOf(String... args) {
        return args.length > 0 && COMMANDS.contains(args[0]) ? args[0] : "treps";
    }

    /** Runs the CLI without exiting the JVM; tests call this. */
    public static int run(String... args) {
        Main main = new Main();
        // picocli reflects over every command it is given (~0.3 s of a 2 s build for all twelve): a line
        // that starts with a command's name gets that command alone; anything else (help, --version,
        // a typo, `help COMMAND`) gets them all, so usage and "did you mean" are as before
        CommandLine cl = args.length > 0 && COMMANDS.contains(args[0]) && !args[0].equals("help")
                ? commandLine(main, List.of(args[0])) : commandLine(main, COMMANDS);
        cl.setExecutionExceptionHandler((ex, commandLine, parseResult) -> report(ex, main.debug, commandLine.getErr(), commandOf(args)));
        cl.setExecutionStrategy(parseResult -> {
            Verbosity.apply(main.quiet, main.verbose, cl);
            long t0 = System.nanoTime();
            int code = new CommandLine.RunLast().execute(parseResult);
            String ran = parseResult.subcommand() != null ? parseResult.subcommand().commandSpec().name() : "treps";
            Verbosity.LOG.fine(ran + " took " + (System.nanoTime() - t0) / 1_000_000 + " ms, exit " + code);
            return code;
        });
        try {
            return cl.execute(args);
        } catch (OutOfMemoryError e) {
            // picocli hands its handler Exceptions only; an Error thrown by the command comes out of execute
            return outOfMemory(e, main.debug, cl.getErr(), commandOf(args));
        } finally {
            Verbosity.reset();
        }
    }

    /** The command tree with the subcommands named; {@link #COMMANDS} gives the whole tree completion and man pages describe. */
    static CommandLine commandLine(Main main, List<String> commands) {
        CommandLine cl = new CommandLine(main);
        for (String name : commands) cl.addSubcommand(name, command(name));
        // every command answers --help and --version, whether or not its class asks for them
        cl.getSubcommands().values().forEach(sub -> {
            sub.getCommandSpec().mixinStandardHelpOptions(true);
            // `treps build --version` printed an empty line: a subcommand has no version string of its own
            if (sub.getCommandSpec().version().length == 0) sub.getCommandSpec().versionProvider(new Version());
        });
        return cl;
    }

    static int report(Exception ex, boolean debug, PrintWriter err, String command) {
        OutOfMemoryError oom = OutOfMemory.find(ex);
        if (oom != null) return outOfMemory(ex, debug, err, command);
        if (debug) ex.printStackTrace(err);
        BadInputException bad = findBadInput(ex);
        if (bad != null) {
            err.println("treps: " + bad.getMessage());
            err.flush();
            return BAD_INPUT;
        }
        err.println("treps: internal error: " + ex + (debug ? "" : " (run again with --debug for details)"));
        err.flush();
        return INTERNAL_ERROR;
    }

    /** One line naming the command, the heap it had and how to give it more; exit code {@link #OUT_OF_MEMORY}. */
    static int outOfMemory(Throwable t, boolean debug, PrintWriter err, String command) {
        if (debug) t.printStackTrace(err);
        err.println(OutOfMemory.line(command, OutOfMemory.find(t)));
        err.flush();
        return OUT_OF_MEMORY;
    }

    private static BadInputException findBadInput(Throwable t) {
        for (Throwable c = t; c != null; c = c.getCause())
            if (c instanceof BadInputException b) return b;
        return null;
    }
}
