package org.treps.render.viewer;

import java.awt.image.BufferedImage;
import java.util.List;
import java.util.Objects;
import java.util.function.Supplier;
import java.util.function.DoubleFunction;
import org.jogamp.java3d.Appearance;
import org.jogamp.java3d.BoundingSphere;
import org.jogamp.java3d.BranchGroup;
import org.jogamp.java3d.Canvas3D;
import org.jogamp.java3d.Texture2D;
import org.jogamp.java3d.TextureAttributes;
import org.jogamp.java3d.TextureUnitState;
import org.jogamp.java3d.Transform3D;
import org.jogamp.java3d.TransformGroup;
import org.jogamp.java3d.View;
import org.jogamp.java3d.utils.behaviors.vp.OrbitBehavior;
import org.jogamp.java3d.utils.universe.SimpleUniverse;
import org.jogamp.vecmath.Point3d;
import org.treps.model.NormalMap;
import org.treps.model.RgbaImage;
import org.treps.render.CanvasSpace;
import org.treps.render.Light;
import org.treps.render.Lighting;
import org.treps.render.Relief;
import org.treps.render.Shading;
import org.treps.render.ReliefMaps;

/**
 * The seed's abstract viewer: it owns the scene graph (universe, locale, a content branch holding the canvas
 * quad under a tilt TransformGroup, and the view branch with an OrbitBehavior and a home transform) and the quad
 * with the maps it shows ({@link CanvasQuad}). A shading model supplies only the {@link Appearance} and how a new
 * {@link Lighting} reaches it. Build one with {@link Viewers#create}; {@link #close()} releases the universe.
 */
public abstract class CanvasViewer implements AutoCloseable {
    /** The quad spans x -1..1 and y -aspect..aspect at z = 0, so the nominal view shows its full width. */
    static final double HALF_WIDTH = 1.0;

    private final CanvasQuad quad;
    protected final CanvasSpace space;
    /** The height field and its horizons, or null: then the viewer lights the flat normal-mapped quad. */
    protected final ReliefMaps reliefMaps;
    private volatile Relief relief;
    /** Hear every {@link #setRelief}, whoever calls it (keys, menus, a restored view state). */
    private final List<java.util.function.Consumer<Relief>> reliefListeners = new java.util.concurrent.CopyOnWriteArrayList<>();
    /** The tracked eye in off-axis mode, which drives the parallax; null elsewhere. */
    private volatile Relief.Eye trackedEye;
    private final Canvas3D canvas;
    private volatile Lighting lighting;
    private SimpleUniverse universe;
    private TransformGroup tilt;
    private OrbitBehavior orbit;
    private final Transform3D home = new Transform3D();
    /** The head tracker's offsets and the light sweep, handed over as one (HeadDrive). */
    private final HeadDrive drive = new HeadDrive(this::repace);
    private ViewerOffset appliedOffset = ViewerOffset.CENTRE;
    private Lighting userLighting;

    /** A growing surface's normals are shown at most this many texels along the longer side ({@link #showGrowing}). */
    public static final int GROWING_SIDE = 512;
    private volatile FrameTick tick;
    /** The room's light, when on, replaces the user's lights in what is shown (userLighting stays the user's). */
    private final RoomLightSwitch roomLight = new RoomLightSwitch(this::relight);
    /** Told whenever a new frame would show something new; an off-screen canvas has no Java 3D loop to wake (ScaledScreen). */
    private volatile Runnable frameWanted = () -> {};
    /** The shown window's height over width when it is not this canvas's (a scaled screen); NaN: the canvas's own. */
    private volatile double windowAspect = Double.NaN;
    /** Frames shown on screen, when something other than Java 3D's own view shows them (ScaledScreen); null: Java 3D's count. */
    private volatile java.util.function.LongSupplier framesShown;

    protected CanvasViewer(Canvas3D canvas, RgbaImage colour, NormalMap normals, Lighting lighting) {
        this(canvas, colour, normals, null, Relief.NONE, lighting);
    }

    protected CanvasViewer(Canvas3D canvas, RgbaImage colour, NormalMap normals, ReliefMaps reliefMaps, Relief relief, Lighting lighting) {
        if (reliefMaps != null && !reliefMaps.heights().sameSize(colour.width(), colour.height()))
            throw new IllegalArgumentException("colour is " + colour.width() + "x" + colour.height() + " but heights are "
                    + reliefMaps.heights().width() + "x" + reliefMaps.heights().height());
        this.reliefMaps = reliefMaps;
        this.relief = Objects.requireNonNull(relief);
        this.quad = new CanvasQuad(colour, normals);
        this.canvas = Objects.requireNonNull(canvas);
        this.space = CanvasSpace.of(colour.width(), colour.height());
        this.lighting = lighting;
        this.userLighting = lighting;
    }

    /** The appearance of the canvas quad under {@code initial}; called once while the scene is built. */
    protected abstract Appearance createAppearance(Lighting initial);

    /** Pushes {@code l} into the live appearance; called on any thread. */
    protected abstract void applyLighting(Lighting l);

    /** Builds and shows the scene; called by {@link Viewers#create} once the subclass is constructed. */
    final void start() {
        universe = new SimpleUniverse(canvas);
        universe.getViewingPlatform().setNominalViewingTransform();
        universe.getViewingPlatform().getViewPlatformTransform().getTransform(home);
        View view = universe.getViewer().getView();
        view.setBackClipDistance(20);
        view.setFrontClipDistance(0.05);

        BoundingSphere everywhere = new BoundingSphere(new Point3d(), 1000);
        orbit = new OrbitBehavior(canvas, OrbitBehavior.REVERSE_ALL);
        orbit.setSchedulingBounds(everywhere);
        orbit.setHomeTransform(home);
        universe.getViewingPlatform().setViewPlatformBehavior(orbit);

        BranchGroup content = new BranchGroup();
        content.setCapability(BranchGroup.ALLOW_DETACH);
        tilt = new TransformGroup();
        tilt.setCapability(TransformGroup.ALLOW_TRANSFORM_WRITE);
        tilt.setCapability(TransformGroup.ALLOW_TRANSFORM_READ);
        tilt.addChild(quad.shape(space.aspect(), createAppearance(lighting)));
        content.addChild(tilt);
        tick = new FrameTick(this::frame, this::freeRuns);
        tick.setSchedulingBounds(everywhere);
        content.addChild(tick);
        content.compile();
        universe.addBranchGraph(content);
    }

    public Canvas3D canvas() { return canvas; }

    /** The colour image shown now ({@link #setMaps} replaces it); a texture supplier reads it when it runs. */
    protected final RgbaImage colour() { return quad.colour(); }

    /** The normals shown now ({@link #setMaps} replaces them); a texture supplier reads them when it runs. */
    protected final NormalMap normals() { return quad.normals(); }

    /** Whether this viewer was given a height field (without one, {@link #setRelief} changes nothing). */
    public boolean hasRelief() { return reliefMaps != null; }

    /**
     * The relief as the shaders get it now: the one set by {@link #setRelief}, with the tracked eye as its parallax
     * eye while off-axis head coupling runs.
     */
    public Relief relief() {
        Relief r = relief;
        Relief.Eye eye = trackedEye;
        return eye != null && r.eye() == null ? r.withEye(eye) : r;
    }

    /** The relief as last set, without the tracked eye. */
    public Relief reliefSetting() { return relief; }

    /** Switches shadows, occlusion or parallax; takes effect on the next frame. */
    public void setRelief(Relief r) {
        relief = Objects.requireNonNull(r);
        applyLighting(lighting);
        frameWanted.run();
        for (var l : reliefListeners) l.accept(r);
    }

    /** {@code listener} hears each relief set from now on, on the caller's thread (a window's menu follows the keys). */
    public void addReliefListener(java.util.function.Consumer<Relief> listener) { reliefListeners.add(Objects.requireNonNull(listener)); }

    public Lighting lighting() { return lighting; }

    /** The lighting as last set (before the head tracker's viewer offset), what a saved view state keeps. */
    public Lighting userLighting() { return userLighting; }

    /** The relief as last set (without the tracked eye). */
    public Relief userRelief() { return relief; }

    /** The shading model this viewer was built for. */
    public abstract Shading shading();

    /**
     * The frame as shown: an off-screen canvas renders one; an on-screen one is read back from the screen (what the
     * user sees, menus excluded), which needs the window to be showing.
     */
    public BufferedImage snapshot() {
        if (canvas.isOffScreen()) return renderOffScreen();
        try {
            java.awt.Point at = canvas.getLocationOnScreen();
            return new java.awt.Robot().createScreenCapture(new java.awt.Rectangle(at.x, at.y, canvas.getWidth(), canvas.getHeight()));
        } catch (java.awt.AWTException | java.awt.IllegalComponentStateException e) {
            throw new IllegalStateException("cannot read the viewer's window back: " + e.getMessage(), e);
        }
    }

    /** Replaces the lighting (light positions, colours, material); takes effect on the next frame. */
    public void setLighting(Lighting l) {
        userLighting = Objects.requireNonNull(l);
        lighting = withViewerOffset(roomLight.lit(l), appliedOffset);
        applyLighting(lighting);
        frameWanted.run();
    }

    /** The room's light: on or off, and the estimate that drives the lights while on (docs/room-light.md). */
    public RoomLightSwitch roomLight() { return roomLight; }

    /** The room light changed: show it, unless it looks the same as what shows (a smoothed estimate creeps every frame). */
    private synchronized void relight() {
        Lighting next = withViewerOffset(roomLight.lit(userLighting), appliedOffset);
        if (org.treps.render.RoomLighting.same(next, lighting)) return;
        lighting = next;
        applyLighting(next);
        frameWanted.run();
    }

    /** Feeds head-tracker offsets in; null stops it and recentres the view. */
    public synchronized void setViewerOffsetSource(ViewerOffset.Source source, HeadCoupling how) {
        handOver(source, how, drive.drivers().sweep());
    }

    /**
     * Moves the first light along {@code path} (seconds since start -> light) every frame, for a gallery screen
     * with no camera; null stops it.
     */
    public synchronized void setLightSweep(DoubleFunction<Light> path) { drive.setSweep(path); }

    /** Sets the light sweep to {@code next} only while {@code expected} is the one running; says whether it did. */
    public synchronized boolean replaceLightSweep(DoubleFunction<Light> expected, DoubleFunction<Light> next) {
        return drive.replaceSweep(expected, next);
    }

    /**
     * Sets the offset source and the light sweep together ({@link #setViewerOffsetSource}, {@link #setLightSweep}):
     * the next frame sees both or neither. A kiosk hands over between tracking and sweeping from the tracker's
     * thread while frames are drawn; set one after the other, a frame could take the old sweep's light and the new
     * head's view (KioskSessionTest read the swept light after tracking came back).
     */
    public synchronized void handOver(ViewerOffset.Source source, HeadCoupling how, DoubleFunction<Light> sweep) {
        drive.handOver(source, how, sweep, this::offsetChanged);
        if (source == null) applyOffset(ViewerOffset.CENTRE);
    }

    /**
     * The offset source has a new offset: the viewer takes it and draws it in its next behaviour pass, at once when it
     * is resting. A {@link ViewerOffset.Notifying} source calls this itself. Any thread, never blocks.
     */
    public void offsetChanged() { drive.offsetChanged(); }

    /** How many times {@link #offsetChanged} was called: frames asked for while the viewer draws on change. */
    public long offsetChanges() { return drive.offsetChanges(); }

    private void repace() {
        FrameTick t = tick;
        // an off-screen canvas runs its frame work in renderOffScreen, which holds this viewer's lock while the
        // renderer draws; a behaviour pass woken now would wait for that lock and the renderer for the pass
        if (t != null && !canvas.isOffScreen()) t.nudge();
        frameWanted.run();
    }

    /** {@code wanted} is told (any thread, it must not block) whenever a frame would show something new; replaces an earlier one. */
    void whenFrameWanted(Runnable wanted) { frameWanted = Objects.requireNonNull(wanted); }

    /**
     * The window this viewer's frames fill has {@code heightOverWidth}, whatever the canvas's size: a scaled screen's
     * buffer changes size with the scale, while the true window's frustum must stay the window's. Re-applies the offset.
     */
    synchronized void setWindowAspect(double heightOverWidth) {
        windowAspect = heightOverWidth;
        if (universe != null) applyOffset(appliedOffset);
        frameWanted.run();
    }

    /** Frames are counted by {@code shown} (frames put on the screen) from now on, for {@link FrameCounter}. */
    void countFramesBy(java.util.function.LongSupplier shown) { framesShown = shown; }

    java.util.function.LongSupplier framesShownCounter() { return framesShown; }

    /**
     * Whether Java 3D draws frame after frame now: while a light sweep moves, or an offset source must be polled
     * (one that is not {@link ViewerOffset.Notifying}); otherwise it draws only when something changes.
     */
    public boolean freeRuns() { return drive.freeRuns(); }

    /** Back to the initial view: orbit home, no tilt. */
    public void resetView() {
        orbit.goHome();
        universe.getViewingPlatform().getViewPlatformTransform().setTransform(home);
        applyOffset(ViewerOffset.CENTRE);
        frameWanted.run();
    }

    /** The view platform's current transform (orbit and reset move it). */
    public Transform3D viewTransform() {
        Transform3D t = new Transform3D();
        universe.getViewingPlatform().getViewPlatformTransform().getTransform(t);
        return t;
    }

    /** The canvas quad's own transform: the tilt a viewer offset gives it (identity at the centre and off-axis). */
    public Transform3D canvasTransform() {
        Transform3D t = new Transform3D();
        tilt.getTransform(t);
        return t;
    }

    /** The offset the view shows now (the last one taken from the source, or the centre). */
    public synchronized ViewerOffset appliedOffset() { return appliedOffset; }

    public Transform3D homeTransform() { return new Transform3D(home); }

    /** Sets the view platform transform, as a drag of the orbit behaviour would. */
    public void setViewTransform(Transform3D t) {
        universe.getViewingPlatform().getViewPlatformTransform().setTransform(t);
    }

    /**
     * Shows new maps of the same size in the running scene, as a live build does (treps view --live): the textures
     * made from a map that changed are made again from it, or refilled in place where the unit can be (the normal
     * texture of a viewer without relief); a colour image with the same pixels leaves the colour textures alone.
     * Any thread.
     */
    public synchronized void setMaps(RgbaImage newColour, NormalMap newNormals) {
        setMaps(newColour, newNormals, 1);
    }

    /**
     * As {@link #setMaps}, for a frame of a surface still being built: the normal texture is refilled at a reduced
     * resolution (one normal in every block of so many texels that the longer side holds at most
     * {@link #GROWING_SIDE}), which makes a live frame a fraction of the cost. The finished maps go in through
     * {@link #setMaps}, which shows them exactly as a viewer opened on them would. Any thread.
     */
    public synchronized void showGrowing(RgbaImage newColour, NormalMap newNormals) {
        setMaps(newColour, newNormals, Math.max(1, (Math.max(space.width(), space.height()) + GROWING_SIDE - 1) / GROWING_SIDE));
    }

    private void setMaps(RgbaImage newColour, NormalMap newNormals, int step) {
        quad.setMaps(newColour, newNormals, step);
        frameWanted.run();
    }

    /**
     * Shows the canvas quad with {@code next} in place of its appearance, keeping the texture units in use (so a
     * subclass builds {@code next} without textures). One scene-graph change, so no frame mixes the two: a shader
     * viewer swaps programs this way when the user switches a compiled-in feature (ShaderVariant).
     */
    protected final synchronized void replaceAppearance(Appearance next) { quad.replaceAppearance(next); }

    /** The texture unit now in {@code slot} of the canvas's appearance (renewing replaces units). */
    protected final TextureUnitState unitAt(int slot) { return quad.unitAt(slot); }

    /**
     * A texture unit whose texture {@code make} builds from {@code reads}, so that {@link #setMaps} can remake it from
     * new maps; {@code refill} (or null) writes the current normals into the unit's texture in place instead.
     */
    protected final TextureUnitState textureUnit(Supplier<Texture2D> make, TextureAttributes attributes, TextureUnits.Reads reads,
            TextureUnits.Refill refill) {
        return quad.textureUnit(make, attributes, reads, refill);
    }

    /** Swaps {@code unit} (from {@link #textureUnit}) for one with a freshly made texture; returns the new unit. */
    protected final synchronized TextureUnitState renewTexture(TextureUnitState unit) {
        return quad.renewTexture(unit);
    }

    /**
     * For an off-screen canvas: renders one frame and returns it. The canvas re-sends its whole GL state each frame
     * (Canvases.offScreen: Java 3D 1.7.2 would otherwise draw every off-screen frame after the first with black
     * textures), so nothing in the scene graph has to change between frames.
     */
    public synchronized BufferedImage renderOffScreen() {
        frame();   // frame-driven behaviours do not wake for off-screen canvases; do their work here
        return renderAgain();
    }

    /** For an off-screen canvas: renders one frame of the state as it is, without the frame work (sweep, offsets). */
    synchronized BufferedImage renderAgain() {
        canvas.renderOffScreenBuffer();
        canvas.waitForOffScreenRendering();
        return canvas.getOffScreenBuffer().getImage();
    }

    /**
     * For an off-screen canvas: renders frames until one was drawn with the state this viewer sets now, and returns it
     * ({@link FramesShowingState}: what a caller wants who has just changed the view and needs the frame that shows it).
     */
    public synchronized BufferedImage renderCurrentView() { return FramesShowingState.render(this); }

    /** What the last frame of an off-screen canvas was drawn with (read back from GL); null before the first or on screen. */
    public DrawnFrame lastDrawnFrame() { return Canvases.lastDrawn(canvas); }

    /**
     * For an off-screen canvas: whether its last frame was drawn with every uniform this viewer sets now (the offset's
     * eye, the lights: read back from GL), so a latency bench can tell the frame that showed a change from one that
     * drew the state before it. False on screen or before the first frame.
     */
    public synchronized boolean lastFrameShowsCurrentState() {
        DrawnFrame drawn = lastDrawnFrame();
        return drawn != null && drawn.mismatch(uniformsNow()) == null;
    }

    /** The uniforms this viewer sets for its current state, which a frame showing it was drawn with; none without a program. */
    protected List<org.treps.render.Uniforms.Value> uniformsNow() { return List.of(); }

    private void frame() {
        HeadDrive.Drivers d = drive.drivers();
        Light swept = drive.sweptLight(d);
        if (swept != null) {
            Lighting base = userLighting.withFirstLight(swept);
            userLighting = base;
            lighting = withViewerOffset(roomLight.lit(base), appliedOffset);
            applyLighting(lighting);
        }
        ViewerOffset.Source source = d.offsets();
        if (source != null) {
            ViewerOffset o = source.current();
            if (o != null) applyOffsetOf(d, o);
        }
    }

    /** Applies {@code o} read from {@code d}'s source, unless a hand-over came since (its centre or source wins). */
    private synchronized void applyOffsetOf(HeadDrive.Drivers d, ViewerOffset o) {
        if (drive.drivers() == d && !o.equals(appliedOffset)) applyOffset(o);
    }

    private synchronized void applyOffset(ViewerOffset o) {
        appliedOffset = o;
        // before the window is laid out the canvas has no size: the painting's own aspect until it has
        double aspect = !Double.isNaN(windowAspect) ? windowAspect
                : canvas.getWidth() > 0 && canvas.getHeight() > 0 ? (double) canvas.getHeight() / canvas.getWidth() : space.aspect();
        trackedEye = HeadPose.apply(o, drive.coupling(), universe.getViewer().getView(), tilt, aspect, space.aspect());
        lighting = withViewerOffset(roomLight.lit(userLighting), o);
        applyLighting(lighting);
    }

    private Lighting withViewerOffset(Lighting l, ViewerOffset o) {
        return HeadPose.lighting(l, o, drive.coupling(), trackedEye, space.aspect());
    }

    @Override public void close() {
        if (universe == null) return;
        try {
            universe.cleanup();
        } catch (NullPointerException race) {
            // Java 3D 1.7.2's View.attachViewPlatform checks its universe field and then uses it, while the
            // renderer thread may clear it in between (seen under load on a full test run); the first try has
            // already detached the view, and a second one finishes removing the locales
            universe.cleanup();
        }
        universe = null;
    }
}
