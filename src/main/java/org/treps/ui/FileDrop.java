package org.treps.ui;

import java.awt.datatransfer.DataFlavor;
import java.awt.datatransfer.UnsupportedFlavorException;
import java.io.File;
import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import javax.swing.TransferHandler;
import org.treps.io.FileKind;

/**
 * Files dropped on the main window: a painting (image, stroke folder, painting.xml) opens in a tab; a chain file
 * replaces the filters of the tab in front (undoable); an LP capture file opens the capture dialog with its lights;
 * anything else is refused naming the file.
 */
final class FileDrop extends TransferHandler {
    private final MainWindow window;

    FileDrop(MainWindow window) {
        this.window = window;
    }

    @Override public boolean canImport(TransferSupport support) {
        if (!support.isDataFlavorSupported(DataFlavor.javaFileListFlavor)) return false;
        if (support.isDrop()) support.setDropAction(COPY);
        return true;
    }

    @Override public boolean importData(TransferSupport support) {
        if (!canImport(support)) return false;
        List<?> files;
        try {
            files = (List<?>) support.getTransferable().getTransferData(DataFlavor.javaFileListFlavor);
        } catch (UnsupportedFlavorException | IOException e) {
            ErrorDialogs.show(window, "reading what was dropped", e);
            return false;
        }
        boolean any = false;
        for (Object f : files) if (f instanceof File file) any |= open(file.toPath());
        return any;
    }

    /** Opens one dropped file by its kind; false when it was refused. */
    boolean open(Path file) {
        switch (FileKind.of(file)) {
            case PAINTING -> window.openPainting(file);
            case CHAIN -> {
                PaintingTab tab = window.currentTab();
                if (tab == null || tab.painting() == null) {
                    ErrorDialogs.refuse(window, file.getFileName() + " is a filter chain: open a painting first, then drop the chain on it.");
                    return false;
                }
                window.actions().chains().load(tab, file);
            }
            case CAPTURE -> window.actions().openCapture(file);
            default -> {
                ErrorDialogs.refuse(window, file + (java.nio.file.Files.exists(file) ? ": not a painting, image, chain or LP file that TRePS opens."
                        : ": no such file or folder."));
                return false;
            }
        }
        return true;
    }
}
