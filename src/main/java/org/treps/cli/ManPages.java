package org.treps.cli;

import java.time.LocalDate;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import org.treps.model.TrepsVersion;
import picocli.CommandLine;
import picocli.CommandLine.Help;
import picocli.CommandLine.Model.ArgSpec;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Model.OptionSpec;
import picocli.CommandLine.Model.PositionalParamSpec;

/**
 * troff man pages (section 1) written from the picocli command model, so they list exactly the options the parser
 * takes: treps(1) with the command list, and treps-COMMAND(1) for each command. Straight to troff rather than
 * picocli-codegen's AsciiDoc, which would need asciidoctor at build time.
 */
final class ManPages {
    private ManPages() {}

    /** treps.1 for the top command. */
    static String top(CommandLine cl, LocalDate date) {
        CommandSpec spec = cl.getCommandSpec();
        StringBuilder out = header("treps", date);
        section(out, "NAME").append("treps \\- ").append(text(first(spec.usageMessage().description()))).append('\n');
        synopsis(out, spec);
        section(out, "DESCRIPTION");
        for (String d : spec.usageMessage().description()) out.append(text(d)).append('\n');
        out.append(".PP\nWith no command and a display, treps opens the designer window.\n");
        options(out, spec);
        section(out, "COMMANDS");
        for (Map.Entry<String, CommandLine> e : cl.getSubcommands().entrySet()) {
            out.append(".TP\n\\fB").append(text(e.getKey())).append("\\fR\n")
               .append(text(first(e.getValue().getCommandSpec().usageMessage().description()))).append('\n');
            if (!e.getKey().equals("help")) out.append("See \\fBtreps\\-").append(text(e.getKey())).append("\\fR(1).\n");
        }
        footer(out, cl);
        return out.toString();
    }

    /** treps-NAME.1 for one subcommand. */
    static String command(String name, CommandLine sub, CommandLine top, LocalDate date) {
        CommandSpec spec = sub.getCommandSpec();
        StringBuilder out = header("treps-" + name, date);
        section(out, "NAME").append("treps\\-").append(text(name)).append(" \\- ").append(text(first(spec.usageMessage().description()))).append('\n');
        synopsis(out, spec);
        section(out, "DESCRIPTION");
        for (String d : spec.usageMessage().description()) out.append(text(d)).append('\n');
        if (!spec.positionalParameters().isEmpty()) {
            section(out, "ARGUMENTS");
            for (PositionalParamSpec p : spec.positionalParameters()) {
                if (p.hidden()) continue;
                out.append(".TP\n\\fI").append(text(p.paramLabel())).append("\\fR\n").append(text(description(p))).append('\n');
            }
        }
        options(out, spec);
        footer(out, top);
        return out.toString();
    }

    private static StringBuilder header(String page, LocalDate date) {
        StringBuilder out = new StringBuilder();
        out.append(".\\\" generated from the picocli command model by org.treps.cli.ShellFiles; do not edit\n");
        out.append(".TH \"").append(page.toUpperCase(java.util.Locale.ROOT).replace("-", "\\-")).append("\" 1 \"")
           .append(date).append("\" \"").append(text(TrepsVersion.line())).append("\" \"TRePS Manual\"\n");
        return out;
    }

    private static void synopsis(StringBuilder out, CommandSpec spec) {
        section(out, "SYNOPSIS");
        String line = new Help(spec, Help.defaultColorScheme(Help.Ansi.OFF)).synopsis(0).trim();
        out.append(text(line.replaceAll("\\s*\\n\\s*", " "))).append('\n');
    }

    private static void options(StringBuilder out, CommandSpec spec) {
        List<OptionSpec> shown = new ArrayList<>();
        for (OptionSpec o : spec.options()) if (!o.hidden()) shown.add(o);
        if (shown.isEmpty()) return;
        section(out, "OPTIONS");
        for (OptionSpec o : shown) {
            out.append(".TP\n");
            List<String> names = new ArrayList<>();
            for (String n : o.names()) names.add("\\fB" + text(n) + "\\fR");
            out.append(String.join(", ", names));
            if (o.typeInfo().isBoolean() == false || o.arity().max() > 0) {
                if (o.arity().max() > 0) out.append(" \\fI").append(text(o.paramLabel())).append("\\fR");
            }
            out.append('\n').append(text(description(o))).append('\n');
        }
    }

    private static void footer(StringBuilder out, CommandLine top) {
        section(out, "EXIT STATUS");
        out.append(".TP\n0\ndone\n.TP\n1\ninternal error (run again with \\fB\\-\\-debug\\fR)\n.TP\n2\nusage error\n")
           .append(".TP\n3\nbad input: one line names the file and what is wrong\n.TP\n4\nout of memory (TREPS_HEAP gives more)\n");
        section(out, "SEE ALSO");
        List<String> pages = new ArrayList<>();
        pages.add("\\fBtreps\\fR(1)");
        for (String n : top.getSubcommands().keySet()) if (!n.equals("help")) pages.add("\\fBtreps\\-" + text(n) + "\\fR(1)");
        out.append(String.join(", ", pages)).append('\n');
        out.append(".PP\nThe user guide: Help > User guide in the window, or /opt/treps/lib/app/docs/user\\-guide.md.\n");
    }

    private static StringBuilder section(StringBuilder out, String name) {
        return out.append(".SH ").append(name).append('\n');
    }

    /** The description as the help shows it: picocli's ${DEFAULT-VALUE} and ${COMPLETION-CANDIDATES} filled in. */
    private static String description(ArgSpec a) {
        String d = String.join(" ", a.description());
        String def = a.defaultValueString();
        d = d.replace("${DEFAULT-VALUE}", def == null ? "" : def);
        if (a.completionCandidates() != null) {
            List<String> all = new ArrayList<>();
            a.completionCandidates().forEach(all::add);
            d = d.replace("${COMPLETION-CANDIDATES}", String.join(", ", all));
        }
        return d;
    }

    private static String first(String[] lines) {
        return lines.length == 0 ? "" : lines[0];
    }

    /** troff-safe text: backslashes escaped, a leading dot or quote cannot start a request, minus signs are minus signs. */
    static String text(String s) {
        String t = s.replace("\\", "\\e").replace("-", "\\-");
        StringBuilder out = new StringBuilder();
        for (String line : t.split("\n", -1)) {
            if (out.length() > 0) out.append('\n');
            if (line.startsWith(".") || line.startsWith("'")) out.append("\\&");
            out.append(line);
        }
        return out.toString();
    }
}
