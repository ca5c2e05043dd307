package org.treps.ui;

import java.awt.Component;
import java.nio.file.Files;
import java.nio.file.Path;
import javax.swing.JCheckBox;
import javax.swing.JComponent;
import javax.swing.JFileChooser;
import javax.swing.JOptionPane;
import javax.swing.filechooser.FileNameExtensionFilter;
import org.treps.compose.BuildOptions;
import org.treps.model.YAxis;
import org.treps.io.maps.HeightMapFiles;
import org.treps.io.maps.NormalMapFiles;
import org.treps.model.HeightMap;
import org.treps.model.NormalMap;
import org.treps.model.Painting;

/**
 * Imports and exports of height and normal maps through io.maps, which checks sizes and refuses
 * images that are not normal maps. An import is one undoable step; an export never writes over the
 * painting's own files.
 */
final class MapFileActions {
    private static final String NORMAL_BITS_KEY = "export.normalBits";
    private final Component parent;
    private final UiSettings settings;

    MapFileActions(Component parent, UiSettings settings) {
        this.parent = parent;
        this.settings = settings;
    }

    void chooseImport(PaintingTab tab, boolean normal) {
        JFileChooser c = chooser("import", normal ? "Import normal map" : "Import height map");
        c.setFileFilter(new FileNameExtensionFilter("Map images (PNG, JPEG, GIF)", "png", "jpg", "jpeg", "gif"));
        if (c.showOpenDialog(parent) != JFileChooser.APPROVE_OPTION) return;
        Path file = c.getSelectedFile().toPath();
        if (normal) importNormal(tab, file);
        else importHeight(tab, file);
    }

    /** Replaces the tab's height map with {@code file}'s; a refused file shows why and changes nothing. */
    boolean importHeight(PaintingTab tab, Path file) {
        Painting p = tab.painting();
        try {
            HeightMap map = HeightMapFiles.read(file, p.width(), p.height());
            settings.rememberFolder("import", file);
            tab.importedMap(file);
            tab.history().edit("import height map " + file.getFileName(), tab.history().value().withHeight(map));
            tab.showMode(PreviewMode.HEIGHT);
            return true;
        } catch (RuntimeException e) {
            tab.error(ErrorDialogs.show(parent, "importing a height map", e));
            return false;
        }
    }

    /** Replaces the tab's normal map with {@code file}'s (Y convention from the file, else OpenGL). */
    boolean importNormal(PaintingTab tab, Path file) {
        Painting p = tab.painting();
        try {
            NormalMap map = NormalMapFiles.read(file, p.width(), p.height(), YAxis.UP);
            settings.rememberFolder("import", file);
            tab.importedMap(file);
            tab.history().edit("import normal map " + file.getFileName(), tab.history().value().withNormal(map));
            tab.showMode(PreviewMode.NORMAL);
            return true;
        } catch (RuntimeException e) {
            tab.error(ErrorDialogs.show(parent, "importing a normal map", e));
            return false;
        }
    }

    void chooseExportHeight(PaintingTab tab, int bits) {
        Path file = chooseTarget(tab, "Export " + bits + "-bit height map", baseName(tab) + "_height" + (bits == 16 ? "16" : "") + ".png");
        if (file != null) exportHeight(tab, file, bits);
    }

    /** The chooser carries a "16 bits a channel" box (remembered), since a normal map's depth matters as much as a height map's. */
    void chooseExportNormal(PaintingTab tab, YAxis y) {
        Path suggested = NormalMapFiles.suggestName(settings.folder("export").resolve(baseName(tab) + ".png"), y);
        JCheckBox deep = new JCheckBox("16 bits a channel (PNG)", settings.getInt(NORMAL_BITS_KEY, 8) == 16);
        deep.setName("export.normal16");
        deep.setToolTipText("16-bit RGB PNG: smooth shading on gentle slopes; 8 bits can show terraces");
        Path file = chooseTarget(tab, "Export normal map (" + (y == YAxis.UP ? "OpenGL" : "DirectX") + ")", suggested.getFileName().toString(), deep);
        if (file == null) return;
        int bits = deep.isSelected() ? 16 : 8;
        settings.put(NORMAL_BITS_KEY, Integer.toString(bits));
        exportNormal(tab, file, y, bits);
    }

    boolean exportHeight(PaintingTab tab, Path file, int bits) {
        try {
            HeightMapFiles.write(tab.height(), file, bits, tab.inputs().toArray());
            settings.rememberFolder("export", file);
            tab.error(null);
            tab.statusBar().timings("Saved " + file.getFileName());
            return true;
        } catch (RuntimeException e) {
            tab.error(ErrorDialogs.show(parent, "exporting the height map", e));
            return false;
        }
    }

    boolean exportNormal(PaintingTab tab, Path file, YAxis y) {
        return exportNormal(tab, file, y, 8);
    }

    boolean exportNormal(PaintingTab tab, Path file, YAxis y, int bits) {
        try {
            NormalMapFiles.write(tab.normal(), file, y, bits, tab.inputs().toArray());
            settings.rememberFolder("export", file);
            tab.error(null);
            tab.statusBar().timings("Saved " + file.getFileName());
            return true;
        } catch (RuntimeException e) {
            tab.error(ErrorDialogs.show(parent, "exporting the normal map", e));
            return false;
        }
    }

    void chooseExportColour(PaintingTab tab) {
        BuildOptions.Colour choice = tab.litControls().colour();
        if (choice == null || tab.composite().imageFor(choice) == null) return;
        Path file = chooseTarget(tab, "Export composited colour", baseName(tab) + "_colour_" + choice.mix().label + ".png");
        if (file != null) exportColour(tab, file);
    }

    /** Writes the strokes' composited colours (the tab's colour choice; build --colour's image) as a PNG. */
    boolean exportColour(PaintingTab tab, Path file) {
        try {
            org.treps.io.ImageFiles.writePng(tab.colour(), file, tab.inputs().toArray());
            settings.rememberFolder("export", file);
            tab.error(null);
            tab.statusBar().timings("Saved " + file.getFileName());
            return true;
        } catch (RuntimeException e) {
            tab.error(ErrorDialogs.show(parent, "exporting the composited colour", e));
            return false;
        }
    }

    private Path chooseTarget(PaintingTab tab, String title, String suggestedName) {
        return chooseTarget(tab, title, suggestedName, null);
    }

    /** @param accessory shown beside the file list (an export option), or null */
    Path chooseTarget(PaintingTab tab, String title, String suggestedName, JComponent accessory) {
        JFileChooser c = chooser("export", title);
        if (accessory != null) c.setAccessory(accessory);
        c.setSelectedFile(settings.folder("export").resolve(suggestedName).toFile());
        if (c.showSaveDialog(parent) != JFileChooser.APPROVE_OPTION) return null;
        Path file = c.getSelectedFile().toPath();
        if (Files.exists(file) && JOptionPane.showConfirmDialog(parent, file.getFileName() + " exists. Replace it?", "Replace file",
                JOptionPane.OK_CANCEL_OPTION, JOptionPane.WARNING_MESSAGE) != JOptionPane.OK_OPTION) return null;
        return file;
    }

    private static String baseName(PaintingTab tab) {
        return tab.painting() == null ? "surface" : tab.painting().name();
    }

    private JFileChooser chooser(String key, String title) {
        JFileChooser c = new JFileChooser(settings.folder(key).toFile());
        c.setName("chooser." + key);
        c.setDialogTitle(title);
        return c;
    }
}
