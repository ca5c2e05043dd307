package org.treps.ui;

import java.awt.Component;
import java.awt.GridLayout;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.ExecutionException;
import java.util.function.Consumer;
import javax.swing.BorderFactory;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JSpinner;
import javax.swing.SpinnerNumberModel;
import javax.swing.SwingWorker;
import org.treps.compose.relief.HorizonBaker;
import org.treps.compose.relief.PaintRoughness;
import org.treps.io.mesh.MeshFiles;
import org.treps.io.mesh.MeshMaterial;
import org.treps.mesh.CanvasMesh;
import org.treps.mesh.GreedyTriangulator;
import org.treps.mesh.MeshSize;
import org.treps.model.HeightMap;
import org.treps.model.NormalMap;
import org.treps.model.RgbaImage;
import org.treps.model.YAxis;

/**
 * Export mesh: the tab's height map as an STL, OBJ or GLB (by the name chosen), through the same code as
 * {@code treps mesh}. The size and error are set beside the file list and remembered; the triangulation
 * runs off the event thread, and the status bar says what was written.
 */
final class MeshFileActions {
    private final Component parent;
    private final UiSettings settings;
    private final MapFileActions maps;

    MeshFileActions(Component parent, UiSettings settings, MapFileActions maps) {
        this.parent = parent;
        this.settings = settings;
        this.maps = maps;
    }

    void chooseExport(PaintingTab tab) {
        JSpinner width = spinner("width", 200, 1, 100_000, 10), depth = spinner("depth", 2, 0, 1000, 0.5),
                base = spinner("base", 2, 0, 1000, 0.5), error = spinner("error", 0.005, 0, 1, 0.001);
        JPanel options = new JPanel(new GridLayout(0, 2, 4, 4));
        options.setBorder(BorderFactory.createTitledBorder("Mesh"));
        options.add(FormLabel.of("Width (mm)", width));
        options.add(width);
        options.add(FormLabel.of("Relief depth (mm)", depth));
        options.add(depth);
        options.add(FormLabel.of("Base (mm, 0: none)", base));
        options.add(base);
        options.add(FormLabel.of("Error (of depth)", error));
        options.add(error);
        String name = (tab.painting() == null ? "surface" : tab.painting().name()) + ".stl";
        Path file = maps.chooseTarget(tab, "Export mesh (.stl, .obj or .glb)", name, options);
        if (file == null) return;
        for (JSpinner s : List.of(width, depth, base, error)) settings.put(key(s.getName()), s.getValue().toString());
        try {
            MeshSize size = new MeshSize(value(width), value(depth), value(base));
            if (MeshFiles.Format.of(file) == MeshFiles.Format.STL && !size.closed()) {
                ErrorDialogs.refuse(parent, "An STL for printing needs a base: set Base above 0 mm, or save as .obj or .glb.");
                return;
            }
            export(tab, file, size, value(error), written -> { });
        } catch (RuntimeException e) {
            tab.error(ErrorDialogs.show(parent, "exporting the mesh", e));
        }
    }

    /** Triangulates and writes off the event thread; {@code done} hears the files written (null after an error dialog). */
    SwingWorker<List<Path>, Void> export(PaintingTab tab, Path file, MeshSize size, double error, Consumer<List<Path>> done) {
        HeightMap height = tab.height();
        NormalMap normals = tab.normal();
        RgbaImage colour = tab.colour();
        YAxis objY = tab.surface() != null ? tab.surface().yAxis() : YAxis.UP;
        Path[] inputs = tab.inputs().toArray();
        double depth = tab.reliefDepth();
        org.treps.render.Varnish coat = tab.litLighting().varnish();
        boolean glb = MeshFiles.Format.of(file) == MeshFiles.Format.GLB;
        tab.statusBar().timings("Meshing " + file.getFileName() + "...");
        SwingWorker<List<Path>, Void> worker = new SwingWorker<>() {
            private CanvasMesh mesh;

            @Override protected List<Path> doInBackground() {
                mesh = CanvasMesh.of(GreedyTriangulator.triangulate(height, error, Integer.MAX_VALUE), size);
                // the GLB's material as treps mesh makes it: occlusion, the paint's roughness, the Lit preview's varnish as a clear coat
                MeshMaterial material = !glb ? null : new MeshMaterial(HorizonBaker.bake(height, depth).ambientOcclusion(),
                        PaintRoughness.of(normals, PaintRoughness.DEFAULT_BASE), coat.gloss(), coat.roughness());
                return MeshFiles.write(mesh, colour, normals, material, objY, file, inputs);
            }

            @Override protected void done() {
                try {
                    List<Path> written = get();
                    settings.rememberFolder("export", file);
                    tab.error(null);
                    tab.statusBar().timings(String.format(Locale.ROOT, "Saved %s: %,d triangles, largest error %.3f mm",
                            file.getFileName(), mesh.triangleCount(), mesh.maxErrorMm()));
                    done.accept(written);
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                } catch (ExecutionException e) {
                    tab.error(ErrorDialogs.show(parent, "exporting the mesh", e.getCause()));
                    done.accept(null);
                }
            }
        };
        worker.execute();
        return worker;
    }

    private JSpinner spinner(String name, double fallback, double min, double max, double step) {
        double v = fallback;
        try {
            v = Math.min(max, Math.max(min, Double.parseDouble(settings.get(key(name), Double.toString(fallback)))));
        } catch (NumberFormatException ignored) {
            // a hand-edited settings file: the default
        }
        JSpinner s = new JSpinner(new SpinnerNumberModel(v, min, max, step));
        s.setName("mesh." + name);
        return s;
    }

    private static String key(String spinnerName) {
        return "mesh." + spinnerName.replace("mesh.", "");
    }

    private static double value(JSpinner s) {
        return ((Number) s.getValue()).doubleValue();
    }
}
