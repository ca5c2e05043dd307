package org.treps;

import static com.tngtech.archunit.lang.syntax.ArchRuleDefinition.classes;
import static com.tngtech.archunit.lang.syntax.ArchRuleDefinition.noClasses;
import static com.tngtech.archunit.library.Architectures.layeredArchitecture;

import com.tngtech.archunit.core.importer.ImportOption;
import com.tngtech.archunit.junit.AnalyzeClasses;
import com.tngtech.archunit.junit.ArchTest;
import com.tngtech.archunit.lang.ArchRule;
import org.treps.model.LayerException;

/** The layering of docs/architecture.md, checked on every build. */
@AnalyzeClasses(packages = "org.treps", importOptions = ImportOption.DoNotIncludeTests.class)
class ArchitectureTest {

    @ArchTest
    static final ArchRule layers_point_one_way = layeredArchitecture()
            .consideringOnlyDependenciesInLayers()
            .withOptionalLayers(true)
            .layer("model").definedBy("org.treps.model..")
            .layer("filters").definedBy("org.treps.filters..")
            // compose.relief (horizon-map bake, ambient occlusion, relief depth) is pure math on a HeightMap, shared by
            // render and `build --ao`; it belongs to compose, below io, so the renderers and the CLI both reach it
            .layer("compose").definedBy("org.treps.compose..")
            // photometric stereo (photos + lights -> normals, albedo, heights) is maths on model types beside compose; io feeds it files
            .layer("capture").definedBy("org.treps.capture..")
            // height field -> error-bounded triangle mesh: pure geometry on model types, written out by io.mesh
            .layer("mesh").definedBy("org.treps.mesh..")
            .layer("io").definedBy("org.treps.io..")
            // the painterly renderer is an algorithm that writes a stroke file: it sits above io, beside render
            .layer("painterly").definedBy("org.treps.painterly..")
            .layer("render").definedBy("org.treps.render..")
            .layer("rti").definedBy("org.treps.rti..")
            // the web page exporter writes the maps and the shaders made from shaders/ into a static folder: on render and io, beside rti
            .layer("web").definedBy("org.treps.web..")
            .layer("track").definedBy("org.treps.track..")
            .layer("ui").definedBy("org.treps.ui..")
            // the gallery kiosk is an application on the viewers, the tracker and the GUI's tracked view: session,
            // lock, log, status, ordered shutdown; cli only parses its options
            .layer("kiosk").definedBy("org.treps.kiosk..")
            .layer("cli").definedBy("org.treps.cli..")
            .whereLayer("cli").mayNotBeAccessedByAnyLayer()
            .whereLayer("kiosk").mayOnlyBeAccessedByLayers("cli")
            .whereLayer("ui").mayOnlyBeAccessedByLayers("kiosk", "cli")
            .whereLayer("track").mayOnlyBeAccessedByLayers("ui", "kiosk", "cli")
            // rti renders its images with the CPU reference and writes files, so it sits on render and io
            .whereLayer("rti").mayOnlyBeAccessedByLayers("ui", "cli")
            .whereLayer("web").mayOnlyBeAccessedByLayers("ui", "cli")
            .whereLayer("render").mayOnlyBeAccessedByLayers("rti", "web", "ui", "kiosk", "cli")
            .whereLayer("painterly").mayOnlyBeAccessedByLayers("ui", "cli")
            .whereLayer("io").mayOnlyBeAccessedByLayers("painterly", "render", "rti", "web", "track", "ui", "kiosk", "cli")
            .whereLayer("mesh").mayOnlyBeAccessedByLayers("io", "painterly", "render", "rti", "web", "track", "ui", "kiosk", "cli")
            .whereLayer("capture").mayOnlyBeAccessedByLayers("io", "painterly", "render", "rti", "web", "track", "ui", "kiosk", "cli")
            .whereLayer("compose").mayOnlyBeAccessedByLayers("mesh", "io", "painterly", "render", "rti", "web", "track", "ui", "kiosk", "cli")
            .whereLayer("filters").mayOnlyBeAccessedByLayers("compose", "mesh", "io", "painterly", "render", "rti", "web", "track", "ui", "kiosk", "cli")
            .because("lower layers must stay usable without the ones above (a batch server has no GUI, a filter has no file)");

    @ArchTest
    static final ArchRule cli_holds_no_kiosk_logic = classes()
            .that().resideInAPackage("org.treps.cli..").and().haveSimpleNameStartingWith("Kiosk")
            .should().haveSimpleNameStartingWith("KioskCommand")
            .because("the kiosk application lives in org.treps.kiosk; the command only parses its options");

    @ArchTest
    static final ArchRule only_ui_touches_swing = noClasses()
            .that().resideOutsideOfPackage("org.treps.ui..")
            .and().areNotAnnotatedWith(LayerException.class)
            .should().dependOnClassesThat().resideInAnyPackage("javax.swing..", "com.formdev..")
            .because("Swing belongs to the GUI; the CLI and batch paths must run without it");

    @ArchTest
    static final ArchRule only_render_touches_gl = noClasses()
            .that().resideOutsideOfPackage("org.treps.render..")
            .and().areNotAnnotatedWith(LayerException.class)
            .should().dependOnClassesThat().resideInAnyPackage("org.jogamp..", "com.jogamp..", "org.lwjgl..")
            .because("Java 3D, JOGL and LWJGL need native GL; only the renderer may load them");

    @ArchTest
    static final ArchRule only_track_touches_opencv = noClasses()
            .that().resideOutsideOfPackage("org.treps.track..")
            .and().areNotAnnotatedWith(LayerException.class)
            .should().dependOnClassesThat().resideInAnyPackage("org.opencv..", "nu.pattern..")
            .because("OpenCV's native library is loaded only by the head tracker");

    @ArchTest
    static final ArchRule only_io_json_touches_gson = noClasses()
            .that().haveNameNotMatching("org\\.treps\\.io\\.Json(\\$.*)?")   // Json and its nested classes (a switch's map)
            .should().dependOnClassesThat().resideInAnyPackage("com.google.gson..")
            .because("one JSON reader and writer: every file's escapes and numbers come out the same way");

    @ArchTest
    static final ArchRule core_has_no_awt = noClasses()
            .that().resideInAnyPackage("org.treps.model..", "org.treps.filters..", "org.treps.compose..", "org.treps.mesh..", "org.treps.capture..")
            .should().dependOnClassesThat().resideInAnyPackage("java.awt..", "javax.imageio..")
            .because("the surface model is plain arrays, so it runs headless and is easy to test");
}
