package org.treps.cli;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.concurrent.Callable;
import org.treps.io.PaintingFiles;
import org.treps.model.Painting;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

/** {@code treps info PAINTING}: validates a painting and prints its size and stroke counts. */
@Command(name = "info", mixinStandardHelpOptions = true,
        description = {"Check a painting (stroke-painting folder, painting.xml or image) and print its size, strokes, atlas pages and layers.",
                "Without --check, the colour image and atlas pages are checked by their headers only (size, format); --check decodes every one."})
public final class InfoCommand implements Callable<Integer> {
    @Parameters(paramLabel = "PAINTING", description = "A stroke-painting folder, its painting.xml, or a PNG/JPEG/GIF/BMP image.")
    Path painting;

    @Option(names = "--check", description = "Also decode the colour image and every atlas page, refusing a truncated or corrupt one.")
    boolean check;

    @Spec CommandSpec spec;

    @Override public Integer call() {
        Painting p;
        try (ConsoleProgress progress = new ConsoleProgress("checking")) {
            p = PaintingFiles.open(painting, progress);
        }
        int decoded = check ? PaintingFiles.decodeEveryImage(p) : 0;
        PrintWriter out = spec.commandLine().getOut();
        for (String line : PaintingSummary.lines(p)) out.println(line);
        if (check) out.println("check: " + decoded + (decoded == 1 ? " image decodes" : " images decode") + " in full");
        out.flush();
        return Main.OK;
    }
}
