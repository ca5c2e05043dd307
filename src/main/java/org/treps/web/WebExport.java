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
import java.util.Set;
import java.util.stream.Stream;
import org.treps.io.AtomicFolders;
import org.treps.io.Json;
import org.treps.model.BadInputException;

/**
 * Writes a web page that shows a {@link WebScene} lit in any browser with WebGL 2: a flat, self-contained folder
 * (index.html, its scripts, the shaders made from shaders/ by {@link WebShaders}, the maps) that opens from
 * {@code file://} and from any static server, with nothing fetched at run time. The folder is swapped in whole
 * ({@link AtomicFolders}); one that exists and is not an earlier export (no {@link #MARKER}) is refused, so no page
 * is mixed into a stranger's files.
 */
public final class WebExport {
    /** The file that marks a folder as a page this command wrote, and so one it may replace. */
    public static final String MARKER = ".treps-web";
    /** The files of an export, the marker included; the page's script ships in the jar under /web. */
    public static final List<String> FILES = List.of("index.html", "treps.js", "camera.js", "cascade.js", "shaders.js", "scene.js", "preview.js", "maps.js", MARKER);

    static final AtomicFolders.Kind KIND = new AtomicFolders.Kind("web page", Set.copyOf(FILES)::contains);

    private WebExport() {}

    /** What was written: the folder, its files in {@link #FILES} order, their bytes, and how many tiles the maps were split into (1: none). */
    public record Report(Path folder, List<Path> files, long bytes, int tiles) {}

    /**
     * Writes {@code scene}'s page into {@code folder}; refuses when {@code folder} is one of {@code inputs}, holds one,
     * or exists holding anything without the marker.
     */
    public static Report write(Path folder, WebScene whole, Path... inputs) {
        refuseStrangers(folder);
        WebScene scene = whole;
        Map<String, Object> maps = WebMaps.of(scene);
        WebScene preview = scene.preview();
        String previewJs = preview == null ? "null" : Json.write(Json.object("width", preview.colour().width(), "height", preview.colour().height(),
                "maps", WebMaps.of(preview))).trim();
        AtomicFolders.write(folder, KIND, dir -> {
            write(dir, "index.html", indexHtml(scene.title()));
            write(dir, "treps.js", resource("treps.js"));
            write(dir, "camera.js", resource("camera.js"));
            write(dir, "cascade.js", "/* The face cascade of the desktop tracker (cascades/" + WebCascade.FILE + ") as data, under its licence:\n\n"
                    + WebCascade.licence().replace("*/", "* /") + "\n*/\nwindow.TREPS_CASCADE = " + Json.writeCompact(WebCascade.json()) + ";\n");
            write(dir, "shaders.js", "// made by treps web from shaders/ (WebShaders); regenerate, do not edit\nwindow.TREPS_SHADERS = "
                    + Json.write(WebShaders.all()).trim() + ";\n");
            write(dir, "scene.js", "// the view the page opens with (treps web's options)\nwindow.TREPS_SCENE = " + Json.write(scene.json()).trim() + ";\n");
            write(dir, "preview.js", "// a small mip level of the maps, drawn while maps.js loads (null: the canvas is small enough without)\n"
                    + "window.TREPS_PREVIEW = " + previewJs + ";\n");
            write(dir, "maps.js", "// the textures as PNG data URLs (a page from file:// may run a script, but not fetch a file)\nwindow.TREPS_MAPS = "
                    + Json.write(maps).trim() + ";\n");
            write(dir, MARKER, Json.write(Json.object("format", "treps-web", "version", 1)));
        }, inputs);
        List<Path> files = new ArrayList<>();
        long bytes = 0;
        for (String f : FILES) {
            Path p = folder.resolve(f);
            files.add(p);
            try {
                bytes += Files.size(p);
            } catch (IOException e) {
                throw new UncheckedIOException(e);
            }
        }
        return new Report(folder, files, bytes, WebMaps.tileCount(scene.colour().width()) * WebMaps.tileCount(scene.colour().height()));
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
