package org.treps.cli;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.concurrent.Callable;
import org.treps.io.PaintingFiles;
import org.treps.model.Painting;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

/** {@code treps info PAINTING}: validates a painting and prints its size and stroke counts. */
@Command(name = "info",
        description = "Check a painting (stroke-painting folder, painting.xml or image) and print its size, strokes, atlas pages and layers.")
public final class InfoCommand implements Callable<Integer> {
    @Parameters(paramLabel = "PAINTING", description = "A stroke-painting folder, its painting.xml, or a PNG/JPEG/GIF/BMP image.")
    Path painting;

    @Spec CommandSpec spec;

    @Override public Integer call() {
        Painting p;
        try (ConsoleProgress progress = new ConsoleProgress("checking")) {
            p = PaintingFiles.open(painting, progress);
        }
        PrintWriter out = spec.commandLine().getOut();
        for (String line : PaintingSummary.lines(p)) out.println(line);
        out.flush();
        return Main.OK;
    }
}
