package org.treps.ui;

import java.awt.BorderLayout;
import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JSplitPane;
import javax.swing.SwingConstants;
import java.util.function.Consumer;
import org.treps.compose.BuildOptions;
import org.treps.compose.FilterTiming;
import org.treps.compose.Surface;
import org.treps.filters.FilterChain;
import org.treps.io.InputFiles;
import org.treps.model.HeightMap;
import org.treps.model.NormalMap;
import org.treps.model.Painting;
import org.treps.model.RgbaImage;
import org.treps.render.Lighting;
import org.treps.render.RenderMode;
import org.treps.compose.relief.ReliefDepth;

/**
 * One open painting: its filter panes on the left, the image pane on the right, its status bar
 * below. Owns the painting, the undo history of its surface edits and the last built maps.
 */
final class PaintingTab extends JPanel {
    private final ImagePane image = new ImagePane();
    private final StatusBar status = new StatusBar();
    private final JPanel filters = new JPanel(new BorderLayout());
    private final List<Runnable> changeListeners = new ArrayList<>();
    private final ValueHistory<TabState> history = new ValueHistory<>(TabState.of(ChainDraft.EMPTY));
    private final PreviewBar previewBar = new PreviewBar(image, this::showMode, this::relight);
    private final MapPreviews previews = new MapPreviews(image, this::relight);
    private final LiveViewers liveViewers = new LiveViewers();
    private Painting painting;
    private final List<Path> importedMaps = new ArrayList<>();
    private Path chainFile;
    private HeightMap builtHeight;
    private NormalMap builtNormal;
    private long loadMillis;
    private ChainPanes chainPanes;
    private BuildWorker build;
    private Surface surface;
    private int liveLitUpdates, litPicturesShown;
    private volatile boolean showingLit;
    private final LitPreview litPreview = new LitPreview(this);
    private final LitControls lit = new LitControls(this::relight, this::colourChoiceChanged, this::error);
    private final CompositeColour composite = new CompositeColour(this);

    PaintingTab() {
        super(new BorderLayout());
        setName("paintingTab");
        filters.setName("filterPanes");
        filters.add(new JLabel("No painting open", SwingConstants.CENTER));
        JPanel right = new JPanel(new BorderLayout());
        JPanel bars = new JPanel(new java.awt.GridLayout(2, 1));
        bars.add(previewBar.bar());
        bars.add(lit.bar());
        right.add(bars, BorderLayout.NORTH);
        right.add(image, BorderLayout.CENTER);
        JSplitPane split = new JSplitPane(JSplitPane.HORIZONTAL_SPLIT, filters, right);
        split.setName("tabSplit");
        split.setResizeWeight(0.25);
        split.setDividerLocation(340);
        add(split, BorderLayout.CENTER);
        add(status, BorderLayout.SOUTH);
        status.cancelButton().addActionListener(e -> cancelWork());
        history.onChange(v -> {
            previews.show(height(), normal());
            fireChange();
        });
    }

    /** Puts {@code p} into this tab, replacing the previous painting and starting a new history. */
    void open(Painting p, long loadMillis, ChainDraft initialChain) {
        this.painting = p;
        this.loadMillis = loadMillis;
        importedMaps.clear();
        chainFile = null;
        cancelWork();
        this.builtHeight = null;
        this.builtNormal = null;
        this.surface = null;
        status.timings(" ");
        composite.reset();
        previews.open(p.colour());
        history.reset(TabState.of(initialChain));
        relight();
        if (chainPanes == null) chainPanes = new ChainPanes(history, this::error);
        // a capture's relief is measured, not built from strokes: a chain would change nothing, so none is offered
        filters.removeAll();
        filters.add(p.measured() != null ? measuredNote(p) : chainPanes, BorderLayout.CENTER);
        filters.revalidate();
        filters.repaint();
        showMode(PreviewMode.COLOUR);
        image.zoomToFit();
        status.painting(describe(p, loadMillis));
        status.error(null);
        fireChange();
    }

    private static JLabel measuredNote(Painting p) {
        JLabel note = new JLabel("<html>Measured from " + p.measured().photos() + " photos: the relief is the capture's,"
                + " so there is no filter chain to edit.</html>", SwingConstants.CENTER);
        note.setName("measuredNote");
        note.setBorder(javax.swing.BorderFactory.createEmptyBorder(8, 8, 8, 8));
        return note;
    }

    /** Whether the tab shows a measured surface (a capture), which has no filter chain to edit. */
    boolean measured() { return painting != null && painting.measured() != null; }

    static String describe(Painting p, long loadMillis) {
        String strokes = StarterChains.isStrokePainting(p) ? String.format("%,d strokes", p.strokeCount()) : "plain image";
        return p.width() + " x " + p.height() + ", " + strokes + ", loaded in " + loadMillis + " ms";
    }

    void showMode(PreviewMode m) {
        image.setMode(m);
        showingLit = m == PreviewMode.LIT;
        previewBar.select(m);
        if (m == PreviewMode.LIT) litPreview.ensure();
    }

    /** Changes the lit preview's mode (and the mode box) and relights it if it is showing. */
    void setLitMode(RenderMode m) { lit.setMode(m); }

    RenderMode litMode() { return lit.mode(); }

    /** The lit preview's (and the viewers') controls: mode, varnish, colour choice. */
    LitControls litControls() { return lit; }

    /** The lighting of the Lit preview and of the viewers opened from this tab: a capture's albedo is lit in linear light. */
    Lighting litLighting() { return lit.lighting().withLinearLight(measured()); }

    /** After a mode, varnish, shadows or colour change: the Lit preview is made again when it is looked at. */
    private void relight() { litPreview.invalidate(); }

    /** Whether the Lit preview casts the relief's shadows (the Shadows button). */
    boolean previewShadows() { return previewBar.shadows(); }

    /** The lit preview's renders (tests). */
    LitPreview litPreview() { return litPreview; }

    Painting painting() { return painting; }

    /** Remembers a height or normal map read into this tab: an input from then on. */
    void importedMap(Path file) { importedMaps.add(file); }

    /** Remembers the chain file last loaded into (or saved from) this tab. */
    void chainFile(Path file) { chainFile = file; }

    /** What an export must never replace: the painting's files, the maps imported here, the tab's chain file, the camera settings. */
    InputFiles inputs() { return chainSaveInputs().and(chainFile); }

    /** What saving the chain must never replace: as {@link #inputs()} less the tab's own chain file, which a save means to replace. */
    InputFiles chainSaveInputs() {
        return InputFiles.of(painting).and(importedMaps.toArray(new Path[0])).and(UiSettings.cameraSettingsFile());
    }

    /** The tab's title: the painting's name and a star when there are unsaved changes. */
    String title() {
        String name = painting == null ? "New" : painting.name();
        return dirty() ? name + " *" : name;
    }

    boolean dirty() { return history.dirty(); }

    ValueHistory<TabState> history() { return history; }

    ImagePane imagePane() { return image; }

    StatusBar statusBar() { return status; }

    /** The two filter trees; null until a painting is open. */
    ChainPanes chainPanes() { return chainPanes; }

    /** The relief depth of the chain being edited (its NormalMap strength), the default when it cannot say. */
    double reliefDepth() {
        try {
            return ReliefDepth.of(history.value().chain().toChain());
        } catch (IllegalArgumentException e) {
            return ReliefDepth.DEFAULT_PX;
        }
    }

    /** The height map in effect: an imported one, else the last build's; null before either. */
    HeightMap height() {
        HeightMap imported = history.value().importedHeight();
        return imported != null ? imported : builtHeight;
    }

    /** The normal map in effect: an imported one, else the last build's. */
    NormalMap normal() {
        NormalMap imported = history.value().importedNormal();
        return imported != null ? imported : builtNormal;
    }

    long loadMillis() { return loadMillis; }

    /** Installs freshly built maps and refreshes the previews. */
    void builtMaps(HeightMap h, NormalMap n) {
        this.builtHeight = h;
        this.builtNormal = n;
        previews.show(height(), normal());
        fireChange();
    }

    /** Shows the lit partial surface while a build runs (the lit live view); on the event thread. {@code changed}: it differs from the frame before. */
    void liveLit(BufferedImage lit, boolean changed) {
        if (build == null) return;   // a frame that arrives after the build ended must not replace the final preview
        if (changed) {
            liveLitUpdates++;
            litPicturesShown++;
        }
        image.setImage(PreviewMode.LIT, lit);
        litPreview.liveFrameShown();
    }

    /** The Lit preview's own render of the maps in effect reached the pane (LitPreview); on the event thread. */
    void litRendered() { litPicturesShown++; }

    /** How many new pictures the Lit preview has shown: live frames that differ from the one before, and its renders (tests). */
    int litPicturesShown() { return litPicturesShown; }

    /** The Java 3D viewers opened from this tab and still open. */
    LiveViewers liveViewers() { return liveViewers; }

    /** Whether the Lit preview is showing; read by the build's threads. */
    boolean showsLit() { return showingLit; }

    /** How many lit live frames the builds of this tab have shown that differed from the frame before. */
    int liveLitUpdates() { return liveLitUpdates; }

    /** Shows a partial height map while a build runs (the live view). */
    void liveHeight(HeightMap partial) { previews.liveHeight(partial); }

    void error(String message) { status.error(message); }

    /** Stops whatever this tab runs in the background (a build); called before the tab closes. */
    void cancelWork() {
        if (build != null) build.requestCancel();
    }

    boolean building() { return build != null; }

    /** How many live height previews the builds of this tab have shown. */
    int liveUpdates() { return previews.liveUpdates(); }

    /** The last finished build, or null. */
    Surface surface() { return surface; }

    /**
     * Builds the surface from the tab's chain in the background; {@code then} runs on the event
     * thread when it succeeds. A build after an import drops the imported maps (one undoable step).
     */
    void build(Consumer<Surface> then) {
        if (build != null || painting == null) return;
        FilterChain chain;
        try {
            chain = history.value().chain().toChain();
        } catch (IllegalArgumentException e) {
            error("Cannot build: " + e.getMessage());
            return;
        }
        TabState s = history.value();
        if (s.importedHeight() != null || s.importedNormal() != null)
            history.edit("build (drops the imported maps)", s.withHeight(null).withNormal(null));
        status.error(null);
        status.progress(0, painting.strokeCount(), Double.NaN);
        status.cancelButton().setEnabled(true);
        // the Lit preview grows live too; any other preview switches to the live height
        if (painting.hasStrokes() && chain.hasStrokeFilters() && !showingLit) showMode(PreviewMode.HEIGHT);
        BuildOptions.Colour choice = lit.colour();
        build = new BuildWorker(this, chain, choice, done -> {
            surface = done;
            if (done.colour() != null) composite.built(choice, done.colour());
            builtMaps(done.heightMap(), done.normalMap());
            liveViewers.show(colour(), done.normalMap(), false);
            status.timings(timingText(done));
            status.timingsTooltip("<html><pre>" + done.timings().format() + "</pre></html>");
            then.accept(done);
        });
        build.execute();
        fireChange();
    }

    void buildFinished(BuildWorker w) {
        if (build == w) build = null;
        fireChange();
        // the choice may have changed while the build ran (it composited the one it started with)
        if (painting != null && lit.colour() != null && composite.imageFor(lit.colour()) == null) composite.request(painting, lit.colour());
        else colourReady();
    }

    /**
     * The colour the previews, the viewers and the mesh export use: the strokes' composited colours when the tab's
     * colour choice asks and they are made, else the painting's own colour image.
     */
    RgbaImage colour() {
        RgbaImage c = composite.imageFor(lit.colour());
        return c != null ? c : painting.colour();
    }

    /** The composited colours and what makes them (tests). */
    CompositeColour composite() { return composite; }

    /** The colour choice changed: previews follow at once for painting.png, or once the composite is made. */
    private void colourChoiceChanged() {
        if (painting == null) return;
        BuildOptions.Colour choice = lit.colour();
        if (choice == null || composite.imageFor(choice) != null) colourReady();
        else if (build == null) composite.request(painting, choice);
    }

    /** The colour in effect changed: the Colour preview shows it, the Lit preview is lit in it. */
    void colourReady() {
        if (painting == null) return;
        RgbaImage c = colour();
        previews.colour(c);
        if (c != litPreview.colourAsked()) relight();
        fireChange();
    }

    /** After a cancelled or failed build: the previews go back to the maps in effect. */
    void restorePreviews() { previews.redraw(height(), normal()); }

    static String timingText(Surface s) {
        StringBuilder b = new StringBuilder(String.format(java.util.Locale.ROOT, "Built in %.0f ms", s.timings().totalMillis()));
        String sep = ": ";
        for (FilterTiming t : s.timings().steps()) {
            b.append(sep).append(t.step()).append(String.format(java.util.Locale.ROOT, " %.0f ms", t.millis()));
            sep = ", ";
        }
        return b.toString();
    }

    void onChange(Runnable r) { changeListeners.add(r); }

    private void fireChange() {
        for (Runnable r : List.copyOf(changeListeners)) r.run();
    }
}
