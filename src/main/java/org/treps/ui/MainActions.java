package org.treps.ui;

import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.Map;
import javax.swing.ButtonGroup;
import javax.swing.JButton;
import javax.swing.JFileChooser;
import javax.swing.JMenu;
import javax.swing.JMenuBar;
import javax.swing.JMenuItem;
import javax.swing.JPopupMenu;
import javax.swing.JRadioButtonMenuItem;
import javax.swing.JToolBar;
import javax.swing.filechooser.FileNameExtensionFilter;
import org.treps.model.YAxis;
import org.treps.render.Shading;

/**
 * Every command of the main window as one {@link UiAction}, and the menu bar and toolbar built
 * from them. Menu items show the accelerators; toolbar buttons show them in their tooltips.
 */
final class MainActions {
    private final MainWindow window;
    private final UiSettings settings;
    private final Map<String, UiAction> all = new LinkedHashMap<>();
    private final ChainFileActions chains;
    private final MapFileActions maps;
    private final MeshFileActions meshes;
    private final WebFileActions webPages;
    private final ViewerLauncher viewers;
    private final RecentFiles recent;

    MainActions(MainWindow window, UiSettings settings) {
        this.window = window;
        this.settings = settings;
        this.chains = new ChainFileActions(window, settings);
        this.maps = new MapFileActions(window, settings);
        this.meshes = new MeshFileActions(window, settings, maps);
        this.webPages = new WebFileActions(window, settings);
        this.viewers = new ViewerLauncher(window);
        this.recent = new RecentFiles(settings, window, window::openPainting);
        define();
        window.onTabChange(this::refresh);
    }

    private void define() {
        add("newTab", "New tab", "Open an empty tab for another painting", "ctrl T", window::newTab);
        add("openStrokes", "Open stroke painting...", "Open a stroke painting: its folder or its painting.xml", "ctrl O", this::chooseStrokePainting);
        add("openImage", "Open image...", "Open a plain image (PNG, JPEG, GIF, BMP); its brightness is the starting height", "ctrl shift O", this::chooseImage);
        add("captureFromPhotos", "Capture from photos...", "Measure a real painting from photos under a moving light (an LP file, or a folder with a glossy sphere) and open it as a tab",
                null, this::openCapture);
        add("closeTab", "Close tab", "Close the painting in front (asks when the chain has unsaved changes)", "ctrl W", () -> window.closeTab(window.currentTab()));
        add("exit", "Exit", "Close every tab and quit TRePS", "ctrl Q", window::closeWindow);

        add("undo", "Undo", "Undo the last chain edit or map import", "ctrl Z", () -> tab().history().undo());
        add("redo", "Redo", "Redo what was undone", "ctrl Y", () -> tab().history().redo());
        add("preferences", "Preferences...", "What TRePS does at start (reopen the last session's tabs)", null, () -> Preferences.show(window, settings));

        add("loadChain", "Load filter chain...", "Replace this tab's filters with a chain saved as XML", "ctrl L", () -> chains.chooseAndLoad(tab()));
        add("saveChain", "Save filter chain...", "Save this tab's stroke and texture filters as an XML chain", "ctrl S", () -> saveChain(tab()));
        for (String preset : new String[] {"Standard", "Simple", "Fast", "Complex"})
            add("preset" + preset, preset, "Replace the filters with the " + preset + " preset chain (undoable)", null, () -> chains.preset(tab(), preset));

        add("build", "Build", "Run the filter chain: strokes to height map to normal map", "F5", () -> tab().build(surface -> {}));
        add("buildView", "Build && View", "Build, then open the lit 3D canvas in one step", "F6", () -> tab().build(s -> viewers.view(tab(), Shading.PHONG)));
        add("cancelBuild", "Cancel build", "Stop the running build; the previous maps stay", "ctrl PERIOD", () -> tab().cancelWork());
        String[] what = {"the colour only, unlit", "the seed's light-map shading (DOT3)", "per-pixel Phong lighting",
                "Blinn-Phong: a softer highlight", "Cook-Torrance: rough, metal-like highlights"};
        for (Shading sh : Shading.values()) {
            String id = "view" + ViewerLauncher.label(sh).replace("-", "");
            add(id, "View as " + ViewerLauncher.label(sh), "Open the lit 3D canvas: " + what[sh.ordinal()] + " (builds first when needed)",
                    "ctrl " + (sh.ordinal() + 1), () -> viewers.view(tab(), sh));
        }
        add("kiosk", "Kiosk (fullscreen)", "Show the lit canvas fullscreen with Phong as a window onto the painting: it follows the visitor's eye; Esc leaves", "F11",
                () -> viewers.kiosk(tab(), Shading.PHONG, true));
        add("kioskTilt", "Kiosk, tilting (fullscreen)", "The kiosk as in 2010: the canvas tilts by the camera settings' painting rotation as the visitor moves", "shift F11",
                () -> viewers.kiosk(tab(), Shading.PHONG, false));
        add("camera", "Camera calibration...", "Set up the head-tracking camera: face box, eye window, centre", null, this::openCamera);
        for (PreviewMode m : PreviewMode.values())
            add("preview" + m.label, "Show " + m.label.toLowerCase(), m.tooltip, "alt " + (m.ordinal() + 1), () -> tab().showMode(m));
        add("zoomFit", "Zoom to fit", "Zoom so the whole picture fits", "ctrl 0", () -> tab().imagePane().zoomToFit());
        add("zoomActual", "Actual size (1:1)", "One picture pixel per screen pixel", "ctrl shift 0", () -> tab().imagePane().actualSize());

        add("importHeight", "Import height map...", "Use an existing height map image for this painting (same size)", null, () -> maps.chooseImport(tab(), false));
        add("importNormal", "Import normal map...", "Use an existing normal map image for this painting (same size)", null, () -> maps.chooseImport(tab(), true));
        add("exportHeight8", "Export height map (8-bit)...", "Save the height map as an 8-bit grayscale PNG", null, () -> maps.chooseExportHeight(tab(), 8));
        add("exportHeight16", "Export height map (16-bit)...", "Save the height map as a 16-bit grayscale PNG (keeps fine detail)", "ctrl E", () -> maps.chooseExportHeight(tab(), 16));
        add("exportNormalGl", "Export normal map (OpenGL)...", "Save the normal map, green up (Blender, OpenGL)", "ctrl shift E", () -> maps.chooseExportNormal(tab(), YAxis.UP));
        add("exportNormalDx", "Export normal map (DirectX)...", "Save the normal map, green down (DirectX, Unreal)", null, () -> maps.chooseExportNormal(tab(), YAxis.DOWN));
        add("exportColour", "Export composited colour...", "Save the strokes' colours composited as the Lit bar's colour choice says (alpha or Kubelka-Munk) as a PNG",
                null, () -> maps.chooseExportColour(tab()));
        add("exportMesh", "Export mesh (STL, OBJ, GLB)...", "Save the surface as a mesh in mm: STL to print, OBJ or GLB with colour and normal map",
                null, () -> meshes.chooseExport(tab()));
        add("exportWeb", "Export web page...", "Save a web page folder that shows the lit relief in any browser (WebGL 2), as treps web does",
                null, () -> webPages.chooseExport(tab()));

        add("userGuide", "User guide", "Read how to go from a painting to exported maps and the kiosk", "F1", () -> GuideViewer.open(window));
        add("shortcuts", "Keyboard shortcuts", "List every command's shortcut", "ctrl SLASH", () -> HelpDialogs.shortcuts(window, all.values()));
        add("about", "About TRePS", "Version, settings folder and log file", null, () -> HelpDialogs.about(window, settings));
    }

    private UiAction add(String id, String label, String tooltip, String key, Runnable handler) {
        UiAction a = new UiAction(id, label.replace("&&", "&"), tooltip, key, handler);
        all.put(id, a);
        return a;
    }

    UiAction get(String id) {
        UiAction a = all.get(id);
        if (a == null) throw new IllegalArgumentException("no action " + id);
        return a;
    }

    Iterable<UiAction> all() { return all.values(); }

    private PaintingTab tab() { return window.currentTab(); }

    /** Enables what makes sense for the front tab; undo and redo name the step they would take. */
    void refresh() {
        PaintingTab t = tab();
        boolean open = t != null && t.painting() != null;
        for (String id : new String[] {"saveChain", "loadChain", "kiosk", "kioskTilt", "importHeight", "importNormal",
                "viewFlat", "viewGouraud", "viewPhong", "viewBlinnPhong", "viewCookTorrance", "zoomFit", "zoomActual",
                "presetStandard", "presetSimple", "presetFast", "presetComplex",
                "previewColour", "previewHeight", "previewNormal", "previewLit"})
            get(id).setEnabled(open);
        boolean maps = open && t.height() != null;
        for (String id : new String[] {"exportHeight8", "exportHeight16"}) get(id).setEnabled(maps);
        get("exportMesh").setEnabled(maps && t.normal() != null);
        get("exportWeb").setEnabled(open && t.normal() != null && t.colour() != null);
        get("exportColour").setEnabled(open && t.litControls().colour() != null && t.composite().imageFor(t.litControls().colour()) != null);
        boolean normals = open && t.normal() != null;
        for (String id : new String[] {"exportNormalGl", "exportNormalDx"}) get(id).setEnabled(normals);
        get("closeTab").setEnabled(t != null);
        get("cancelBuild").setEnabled(t != null && t.building());
        get("build").setEnabled(open && !t.building());
        get("buildView").setEnabled(open && !t.building());
        UiAction undo = get("undo"), redo = get("redo");
        undo.setEnabled(t != null && t.history().canUndo());
        redo.setEnabled(t != null && t.history().canRedo());
        undo.putValue(javax.swing.Action.NAME, undo.isEnabled() ? t.history().undoName() : "Undo");
        redo.putValue(javax.swing.Action.NAME, redo.isEnabled() ? t.history().redoName() : "Redo");
    }

    JMenuBar menuBar() {
        JMenuBar bar = new JMenuBar();
        JMenu file = menu("File", 'F', "newTab", "openStrokes", "openImage", "captureFromPhotos");
        file.add(recent.menu());
        file.addSeparator();
        file.add(item("exportWeb"));
        file.addSeparator();
        file.add(item("closeTab"));
        file.addSeparator();
        file.add(item("exit"));
        bar.add(file);
        bar.add(menu("Edit", 'E', "undo", "redo", null, "preferences"));
        JMenu chain = menu("Chain", 'C', "loadChain", "saveChain", null);
        JMenu presets = new JMenu("Presets");
        presets.setName("menuPresets");
        for (String p : new String[] {"Standard", "Simple", "Fast", "Complex"}) presets.add(item("preset" + p));
        chain.add(presets);
        bar.add(chain);
        bar.add(menu("Build", 'B', "build", "buildView", "cancelBuild"));
        JMenu view = menu("View", 'V', "previewColour", "previewHeight", "previewNormal", "previewLit", null, "zoomFit", "zoomActual", null,
                "viewFlat", "viewGouraud", "viewPhong", "viewBlinnPhong", "viewCookTorrance", null, "kiosk", "kioskTilt", "camera", null);
        view.add(lookAndFeelMenu());
        bar.add(view);
        bar.add(menu("Maps", 'M', "importHeight", "importNormal", null, "exportHeight8", "exportHeight16", "exportNormalGl", "exportNormalDx", "exportMesh", "exportColour"));
        bar.add(menu("Help", 'H', "userGuide", "shortcuts", null, "about"));
        MenuMnemonics.assign(bar);
        return bar;
    }

    private JMenu menu(String title, char mnemonic, String... ids) {
        JMenu m = new JMenu(title);
        m.setName("menu" + title);
        m.setMnemonic(mnemonic);
        for (String id : ids) {
            if (id == null) m.addSeparator();
            else m.add(item(id));
        }
        return m;
    }

    private JMenuItem item(String id) {
        JMenuItem item = new JMenuItem(get(id));
        item.setName("menu." + id);
        item.setToolTipText(get(id).tooltip());
        return item;
    }

    private JMenu lookAndFeelMenu() {
        JMenu m = new JMenu("Look and feel");
        m.setName("menuLookAndFeel");
        ButtonGroup group = new ButtonGroup();
        for (LookAndFeelChoice c : LookAndFeelChoice.values()) {
            JRadioButtonMenuItem item = new JRadioButtonMenuItem(c.label, c.isCurrent());
            item.setName("laf." + c.name());
            item.setToolTipText("Switch the whole window to the " + c.label + " look; remembered for next time");
            item.addActionListener(e -> window.useLookAndFeel(c));
            group.add(item);
            m.add(item);
        }
        return m;
    }

    JToolBar toolBar() {
        JToolBar bar = new JToolBar("Tools");
        bar.setName("toolBar");
        bar.setFloatable(false);
        String[][] buttons = {{"newTab", "New"}, {"openStrokes", "Open painting"}, {"openImage", "Open image"}, null,
                {"undo", "Undo"}, {"redo", "Redo"}, null, {"loadChain", "Load chain"}, {"saveChain", "Save chain"}};
        for (String[] b : buttons) addButton(bar, b);
        bar.add(popupButton("Presets", "Replace the filters with a preset chain", "presetStandard", "presetSimple", "presetFast", "presetComplex"));
        bar.addSeparator();
        addButton(bar, new String[] {"build", "Build"});
        addButton(bar, new String[] {"buildView", "Build & View"});
        bar.add(popupButton("View as", "Open the lit 3D canvas with a shading model", "viewFlat", "viewGouraud", "viewPhong", "viewBlinnPhong", "viewCookTorrance"));
        addButton(bar, new String[] {"kiosk", "Kiosk"});
        addButton(bar, new String[] {"camera", "Camera"});
        bar.addSeparator();
        bar.add(popupButton("Import", "Use an existing height or normal map for this painting", "importHeight", "importNormal"));
        bar.add(popupButton("Export", "Save the height or normal map", "exportHeight8", "exportHeight16", "exportNormalGl", "exportNormalDx", "exportMesh", "exportColour"));
        return bar;
    }

    /** {id, short label}, or null for a separator; the tooltip keeps the full description and shortcut. */
    private void addButton(JToolBar bar, String[] idAndLabel) {
        if (idAndLabel == null) {
            bar.addSeparator();
            return;
        }
        JButton b = bar.add(get(idAndLabel[0]));
        b.setName("tool." + idAndLabel[0]);
        b.setHideActionText(true);
        b.setText(idAndLabel[1]);
        b.setFocusable(false);
    }

    private JButton popupButton(String label, String tooltip, String... ids) {
        JButton b = new JButton(label + " \u25be");
        b.setName("tool." + label.replace(" ", ""));
        b.setToolTipText(tooltip);
        b.setFocusable(false);
        JPopupMenu popup = new JPopupMenu();
        for (String id : ids) popup.add(item(id));
        b.addActionListener(e -> popup.show(b, 0, b.getHeight()));
        return b;
    }

    private void chooseStrokePainting() {
        JFileChooser chooser = chooser("painting", "Open stroke painting");
        chooser.setFileSelectionMode(JFileChooser.FILES_AND_DIRECTORIES);
        chooser.setFileFilter(new FileNameExtensionFilter("Stroke painting (folder or painting.xml)", "xml"));
        if (chooser.showOpenDialog(window) == JFileChooser.APPROVE_OPTION) window.openPainting(chooser.getSelectedFile().toPath());
    }

    private void chooseImage() {
        JFileChooser chooser = chooser("painting", "Open image");
        chooser.setFileFilter(new FileNameExtensionFilter("Images (PNG, JPEG, GIF, BMP)", "png", "jpg", "jpeg", "gif", "bmp"));
        if (chooser.showOpenDialog(window) == JFileChooser.APPROVE_OPTION) window.openPainting(chooser.getSelectedFile().toPath());
    }

    JFileChooser chooser(String folderKey, String title) {
        JFileChooser chooser = new JFileChooser(settings.folder(folderKey).toFile());
        chooser.setName("chooser." + folderKey);
        chooser.setDialogTitle(title);
        return chooser;
    }

    /** Saves the tab's chain through a file chooser; false when the designer cancelled or it failed. */
    boolean saveChain(PaintingTab tab) {
        return chains.chooseAndSave(tab);
    }

    ChainFileActions chains() { return chains; }

    RecentFiles recent() { return recent; }

    MapFileActions maps() { return maps; }

    MeshFileActions meshes() { return meshes; }

    WebFileActions webPages() { return webPages; }

    ViewerLauncher viewers() { return viewers; }

    private CameraCalibrationDialog camera;

    /** One calibration dialog at a time; asking again brings it to the front. */
    void openCamera() {
        if (camera == null || !camera.isDisplayable()) camera = new CameraCalibrationDialog(window);
        camera.setVisible(true);
        camera.toFront();
    }

    CameraCalibrationDialog cameraDialog() { return camera; }

    private CaptureDialog capture;

    void openCapture() {
        if (capture == null || !capture.isDisplayable()) capture = new CaptureDialog(window, window::openPainting);
        capture.setVisible(true);
        capture.toFront();
    }

    /** The capture dialog, started from {@code lp} (a dropped or double-clicked LP file). */
    void openCapture(Path lp) {
        openCapture();
        capture.startFrom(lp);
    }

    CaptureDialog captureDialog() { return capture; }

    static Path pathOf(JFileChooser c) { return c.getSelectedFile().toPath(); }
}
