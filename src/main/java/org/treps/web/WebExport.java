package org.treps.web;

import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.LinkOption;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.function.Supplier;
import java.util.stream.Stream;
import org.treps.io.AtomicFolders;
import org.treps.io.Json;
import org.treps.model.BadInputException;

/**
 * Writes a web page that shows a {@link WebScene} lit in any browser with WebGL 2: a self-contained folder
 * (index.html, its scripts, the shaders made from shaders/ by {@link WebShaders}, the maps, and for a large canvas
 * its tiles under tiles/, WebPyramid) that opens from
 * {@code file://} and from any static server, with nothing fetched at run time. The folder is swapped in whole
 * ({@link AtomicFolders}); one that exists and is not an earlier export (no {@link #MARKER}) is refused, so no page
 * is mixed into a stranger's files.
 */
public final class WebExport {
    /** The file that marks a folder as a page this command wrote, and so one it may replace. */
    public static final String MARKER = ".treps-web";
    /** The files of an export, the marker included; the page's script ships in the jar under /web. */
    public static final List<String> FILES = List.of("index.html", "treps.js", "camera.js", "cascade.js", "shaders.js", "scene.js", "preview.js", "maps.js", MARKER);

    static final AtomicFolders.Kind KIND = new AtomicFolders.Kind("web page", name -> FILES.contains(name) || WebExport.TILES.equals(name));

    private WebExport() {}

    /**
     * What was written: the folder, its files ({@link #FILES} order, then the tile scripts), their bytes, and how many
     * tiles the full-resolution level was cut into (1: none, the maps in maps.js).
     */
    public record Report(Path folder, List<Path> files, long bytes, int tiles) {}

    /** The folder of the tile scripts of a large canvas (WebPyramid), which the page loads as its view needs them. */
    public static final String TILES = "tiles";

    /**
     * Writes {@code scene}'s page into {@code folder}; refuses when {@code folder} is one of {@code inputs}, holds one,
     * or exists holding anything without the marker.
     */
    public static Report write(Path folder, WebScene scene, Path... inputs) {
        int w = scene.colour().width(), h = scene.colour().height();
        return write(folder, scene.title(), w, h, scene.json(), () -> WebMaps.of(scene),
                dir -> WebTiles.write(dir, WebTiles.rows(scene), scene.fullHorizons(), scene.relief() == null ? 0 : scene.relief().depth(), scene::with), inputs);
    }

    /** As {@link #write(Path, WebScene, Path...)}, for a canvas longer than {@link WebScene#PREVIEW_ABOVE} whose maps stay in their files' samples. */
    public static Report write(Path folder, WebFileScene scene, Path... inputs) {
        WebMapFiles m = scene.maps();
        return write(folder, scene.title(), m.width(), m.height(), scene.json(), () -> {
            throw new IllegalStateException("a canvas that needs no tiles goes as a WebScene");
        }, dir -> WebTiles.write(dir, m.rows(), scene.fullHorizons(), m.depthPx(),
                (c, n, r) -> new WebScene(scene.title(), c, n, r, scene.shading(), scene.lighting(), scene.reliefSettings(), scene.fullHorizons())), inputs);
    }

    /** Writes the tile scripts into a folder; returns the coarsest level of detail, of which the overview is made. */
    private interface TileWriter {
        WebScene write(Path dir) throws IOException;
    }

    /** Whether a {@code width x height} canvas goes as an overview and tiles (what {@link WebFileScene} is for). */
    public static boolean tiled(int width, int height) {
        return WebPyramid.applies(width, height);
    }

    private static Report write(Path folder, String title, int w, int h, Map<String, Object> sceneJson, Supplier<Map<String, Object>> small,
                                TileWriter tiles, Path... inputs) {
        refuseStrangers(folder);
        boolean pyramid = WebPyramid.applies(w, h);
        AtomicFolders.write(folder, KIND, dir -> {
            write(dir, "index.html", indexHtml(title));
            write(dir, "treps.js", resource("treps.js"));
            write(dir, "camera.js", resource("camera.js"));
            write(dir, "cascade.js", "/* The face cascade of the desktop tracker (cascades/" + WebCascade.FILE + ") as data, under its licence:\n\n"
                    + WebCascade.licence().replace("*/", "* /") + "\n*/\nwindow.TREPS_CASCADE = " + Json.writeCompact(WebCascade.json()) + ";\n");
            write(dir, "shaders.js", "// made by treps web from shaders/ (WebShaders); regenerate, do not edit\nwindow.TREPS_SHADERS = "
                    + Json.write(WebShaders.all()).trim() + ";\n");
            write(dir, "scene.js", "// the view the page opens with (treps web's options)\nwindow.TREPS_SCENE = " + Json.write(sceneJson).trim() + ";\n");
            Object maps, overview = null;
            if (pyramid) {
                Files.createDirectory(dir.resolve(TILES));
                List<WebPyramid.Level> levels = WebPyramid.levels(w, h);
                WebScene last = tiles.write(dir);
                WebScene o = last.shrunk(WebPyramid.overviewFactor(w, h) / levels.get(levels.size() - 1).factor());
                overview = Json.object("width", o.colour().width(), "height", o.colour().height(), "maps", WebMaps.overview(o));
                maps = Json.object("levels", levelsJson(w, h));
            } else {
                maps = small.get();
            }
            write(dir, "preview.js", "// the overview of a large canvas, drawn while the tiles its view needs load (null: the canvas is small enough without)\n"
                    + "window.TREPS_PREVIEW = " + (overview == null ? "null" : Json.write(overview).trim()) + ";\n");
            write(dir, "maps.js", "// " + (pyramid ? "the levels of detail and their tiles, each tile's maps in a script of its own under tiles/"
                    : "the textures as PNG data URLs") + " (a page from file:// may run a script, but not fetch a file)\nwindow.TREPS_MAPS = "
                    + Json.write(maps).trim() + ";\n");
            write(dir, MARKER, Json.write(Json.object("format", "treps-web", "version", 1)));
        }, inputs);
        List<Path> files = new ArrayList<>();
        for (String f : FILES) files.add(folder.resolve(f));
        if (pyramid)
            for (WebPyramid.Level l : WebPyramid.levels(w, h))
                for (WebPyramid.Tile t : l.tiles()) files.add(folder.resolve(t.script()));
        long bytes = 0;
        for (Path p : files) {
            try {
                bytes += Files.size(p);
            } catch (IOException e) {
                throw new UncheckedIOException(e);
            }
        }
        return new Report(folder, files, bytes, pyramid ? WebPyramid.levels(w, h).get(0).tiles().size() : 1);
    }

    private static List<Object> levelsJson(int w, int h) {
        List<Object> levels = new ArrayList<>();
        for (WebPyramid.Level l : WebPyramid.levels(w, h)) {
            List<Object> tiles = new ArrayList<>();
            for (WebPyramid.Tile t : l.tiles()) tiles.add(t.json());
            levels.add(Json.object("factor", l.factor(), "width", l.width(), "height", l.height(), "tiles", tiles));
        }
        return levels;
    }

    private static void refuseStrangers(Path folder) {
        if (!Files.isDirectory(folder) || Files.exists(folder.resolve(MARKER), LinkOption.NOFOLLOW_LINKS)) return;
        try (Stream<Path> entries = Files.list(folder)) {
            if (entries.findAny().isPresent())
                throw new BadInputException(folder, "exists and is not a page treps web wrote (no " + MARKER
                        + "); choose a new or empty folder, so the page is not mixed into other files");
        } catch (IOException e) {
            throw new BadInputException(folder, "cannot list the folder (" + e.getMessage() + ")", e);
        }
    }

    private static void write(Path dir, String name, String text) throws IOException {
        Files.writeString(dir.resolve(name), text, StandardCharsets.UTF_8);
    }

    static String indexHtml(String title) {
        return resource("index.html").replace("{{TITLE}}", escape(title));
    }

    private static String escape(String s) {
        return s.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;").replace("\"", "&quot;");
    }

    static String resource(String name) {
        try (InputStream in = WebExport.class.getResourceAsStream("/web/" + name)) {
            if (in == null) throw new IllegalStateException("/web/" + name + " is missing from the classpath");
            return new String(in.readAllBytes(), StandardCharsets.UTF_8);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }
}
