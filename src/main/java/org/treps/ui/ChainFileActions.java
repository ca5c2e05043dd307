package org.treps.ui;

import java.awt.Component;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import javax.swing.JFileChooser;
import javax.swing.JOptionPane;
import javax.swing.filechooser.FileNameExtensionFilter;
import org.treps.filters.FilterChain;
import org.treps.io.chain.ChainFiles;
import org.treps.io.chain.ChainPresets;
import org.treps.model.Painting;

/** Load, save and preset chains for a tab, through the chain XML code in io. */
final class ChainFileActions {
    private final Component parent;
    private final UiSettings settings;

    ChainFileActions(Component parent, UiSettings settings) {
        this.parent = parent;
        this.settings = settings;
    }

    boolean chooseAndSave(PaintingTab tab) {
        JFileChooser c = chooser("Save filter chain");
        Painting p = tab.painting();
        c.setSelectedFile(settings.folder("chain").resolve((p == null ? "chain" : p.name()) + ".chain.xml").toFile());
        if (c.showSaveDialog(parent) != JFileChooser.APPROVE_OPTION) return false;
        Path file = c.getSelectedFile().toPath();
        if (!file.getFileName().toString().toLowerCase(Locale.ROOT).endsWith(".xml")) file = file.resolveSibling(file.getFileName() + ".xml");
        if (Files.exists(file) && JOptionPane.showConfirmDialog(parent, file.getFileName() + " exists. Replace it?", "Replace file",
                JOptionPane.OK_CANCEL_OPTION, JOptionPane.WARNING_MESSAGE) != JOptionPane.OK_OPTION) return false;
        return save(tab, file);
    }

    /** Writes the tab's filters, switched-off ones marked as such, to {@code file}; false (after a dialog) when it cannot. */
    boolean save(PaintingTab tab, Path file) {
        try {
            FilterChain chain = tab.history().value().chain().toChain();
            ChainFiles.write(chain, file, tab.chainSaveInputs().toArray());
            settings.rememberFolder("chain", file);
            tab.chainFile(file);
            tab.history().markSaved();
            return true;
        } catch (RuntimeException e) {
            tab.error(ErrorDialogs.show(parent, "saving the filter chain", e));
            return false;
        }
    }

    void chooseAndLoad(PaintingTab tab) {
        JFileChooser c = chooser("Load filter chain");
        if (c.showOpenDialog(parent) == JFileChooser.APPROVE_OPTION) load(tab, c.getSelectedFile().toPath());
    }

    /** Replaces the tab's chain with the file's, as one undoable step; a bad file changes nothing. */
    void load(PaintingTab tab, Path file) {
        try {
            FilterChain chain = ChainFiles.read(file);
            settings.rememberFolder("chain", file);
            tab.chainFile(file);
            TabState s = tab.history().value();
            tab.history().edit("load chain " + file.getFileName(), s.withChain(ChainDraft.of(chain)));
            tab.history().markSaved();
        } catch (RuntimeException e) {
            tab.error(ErrorDialogs.show(parent, "loading the filter chain", e));
        }
    }

    void preset(PaintingTab tab, String name) {
        try {
            FilterChain chain = ChainPresets.load(name);
            TabState s = tab.history().value();
            tab.history().edit("preset " + name, s.withChain(ChainDraft.of(chain)));
        } catch (RuntimeException e) {
            tab.error(ErrorDialogs.show(parent, "loading the " + name + " preset", e));
        }
    }

    private JFileChooser chooser(String title) {
        JFileChooser c = new JFileChooser(settings.folder("chain").toFile());
        c.setName("chooser.chain");
        c.setDialogTitle(title);
        c.setFileFilter(new FileNameExtensionFilter("Filter chains (XML)", "xml"));
        return c;
    }
}
