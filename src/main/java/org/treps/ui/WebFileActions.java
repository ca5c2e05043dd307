package org.treps.ui;

import java.awt.Component;
import java.nio.file.Path;
import java.util.Locale;
import java.util.concurrent.ExecutionException;
import java.util.function.Consumer;
import javax.swing.JFileChooser;
import javax.swing.SwingWorker;
import org.treps.model.HeightMap;
import org.treps.model.NormalMap;
import org.treps.model.RgbaImage;
import org.treps.render.Lighting;
import org.treps.render.Relief;
import org.treps.render.ReliefMaps;
import org.treps.render.Shading;
import org.treps.web.WebExport;
import org.treps.web.WebScene;

/**
 * File > Export web page: the tab's surface as a static web page folder, through the same code as {@code treps web},
 * lit as the Lit preview is (its mode and varnish) with Phong, shadows and occlusion. The horizon bake and the maps'
 * encoding run off the event thread; the status bar says what was written.
 */
final class WebFileActions {
    private final Component parent;
    private final UiSettings settings;

    WebFileActions(Component parent, UiSettings settings) {
        this.parent = parent;
        this.settings = settings;
    }

    void chooseExport(PaintingTab tab) {
        JFileChooser c = new JFileChooser(settings.folder("export").toFile());
        c.setName("chooser.web");
        c.setDialogTitle("Export web page (a folder: new, empty, or an earlier export)");
        // files too, or the chooser would not show the suggested name of a folder that does not exist yet (and an
        // approve would take the folder on show instead); a plain file chosen is refused with the one-line message
        c.setFileSelectionMode(JFileChooser.FILES_AND_DIRECTORIES);
        String name = (tab.painting() == null ? "surface" : tab.painting().name()) + "-web";
        c.setSelectedFile(settings.folder("export").resolve(name).toFile());
        if (c.showSaveDialog(parent) != JFileChooser.APPROVE_OPTION) return;
        export(tab, c.getSelectedFile().toPath(), report -> { });
    }

    /** Writes the page off the event thread; {@code done} hears what was written (null after an error dialog). */
    SwingWorker<WebExport.Report, Void> export(PaintingTab tab, Path folder, Consumer<WebExport.Report> done) {
        RgbaImage colour = tab.colour();
        NormalMap normals = tab.normal();
        HeightMap height = tab.height();
        double depth = tab.reliefDepth();
        Lighting lighting = tab.litLighting();
        String title = tab.painting() == null ? "surface" : tab.painting().name();
        Path[] inputs = tab.inputs().toArray();
        tab.statusBar().timings("Writing the web page " + folder.getFileName() + "...");
        SwingWorker<WebExport.Report, Void> worker = new SwingWorker<>() {
            @Override protected WebExport.Report doInBackground() {
                ReliefMaps relief = height == null ? null : ReliefMaps.bake(height, depth);
                WebScene scene = new WebScene(title, colour, normals, relief, Shading.PHONG, lighting, Relief.DEFAULT);
                return WebExport.write(folder, scene, inputs);
            }

            @Override protected void done() {
                try {
                    WebExport.Report report = get();
                    settings.rememberFolder("export", folder.toAbsolutePath().getParent());
                    tab.error(null);
                    tab.statusBar().timings(String.format(Locale.ROOT, "Saved the web page %s (%.1f MB): open its index.html in a browser",
                            folder.getFileName(), report.bytes() / 1e6));
                    done.accept(report);
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                } catch (ExecutionException e) {
                    tab.error(ErrorDialogs.show(parent, "exporting the web page", e.getCause()));
                    done.accept(null);
                }
            }
        };
        worker.execute();
        return worker;
    }
}
