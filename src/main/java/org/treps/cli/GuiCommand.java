package org.treps.cli;

import java.nio.file.Path;
import java.util.concurrent.Callable;
import org.treps.model.BadInputException;
import org.treps.ui.TrepsGui;
import picocli.CommandLine.Command;
import picocli.CommandLine.Parameters;

/** {@code treps gui [PAINTING]}: the designer's window. */
@Command(name = "gui", mixinStandardHelpOptions = true,
        description = "Open the designer window (filter trees, build, preview, export), optionally with a painting.")
final class GuiCommand implements Callable<Integer> {
    @Parameters(arity = "0..1", paramLabel = "PAINTING", description = "A stroke painting folder, its painting.xml, or an image (the desktop entry passes what was double-clicked).")
    Path painting;

    @Override public Integer call() throws InterruptedException {
        if (!TrepsGui.displayAvailable())
            throw new BadInputException("no display: the designer window needs a screen (set DISPLAY, or use xvfb-run)");
        TrepsGui.runUntilClosed(painting);
        return Main.OK;
    }
}
