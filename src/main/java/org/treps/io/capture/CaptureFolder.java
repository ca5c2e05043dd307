package org.treps.io.capture;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import org.treps.io.AtomicFiles;
import org.treps.io.ImageFiles;
import org.treps.io.Json;
import org.treps.io.maps.HeightMapFiles;
import org.treps.io.maps.NormalMapFiles;
import org.treps.model.BadInputException;
import org.treps.model.MeasuredSurface;
import org.treps.model.Painting;
import org.treps.model.YAxis;

/**
 * A capture's output folder as a painting (docs/stroke-format.md, "Capture folders"): a folder is one when it
 * holds {@value #MANIFEST}, which names its maps. {@code NAME_albedo.png} is the colour, {@code NAME_normal_gl.png}
 * and {@code NAME_height.png} the surface, {@code depthMm} (when the capture had a scale) the relief's depth.
 */
public final class CaptureFolder {
    public static final String MANIFEST = "capture.json";
    static final String FORMAT = "treps-capture";

    private CaptureFolder() {}

    /** Whether {@code folder} is a capture folder: it holds {@value #MANIFEST}. */
    public static boolean is(Path folder) {
        return Files.isDirectory(folder) && Files.isRegularFile(folder.resolve(MANIFEST));
    }

    /** Every plain file in {@code folder}, known without reading the manifest: what a batch may not write over. */
    public static Path[] filesIn(Path folder) {
        try (java.util.stream.Stream<Path> s = Files.list(folder)) {
            return s.filter(Files::isRegularFile).toArray(Path[]::new);
        } catch (IOException e) {
            throw new BadInputException(folder, "cannot list the folder (" + e.getMessage() + ")", e);
        }
    }

    /** The files of a capture called {@code name} in {@code folder}. */
    public record Names(Path normal, Path height, Path albedo, Path confidence, Path lights, Path manifest) {
        public static Names of(Path folder, String name) {
            return new Names(folder.resolve(name + "_normal_gl.png"), folder.resolve(name + "_height.png"), folder.resolve(name + "_albedo.png"),
                    folder.resolve(name + "_confidence.png"), folder.resolve(name + ".lp"), folder.resolve(MANIFEST));
        }

        public List<Path> all() { return List.of(normal, height, albedo, confidence, lights, manifest); }
    }

    /** Writes the manifest last, once every map it names is in place; atomically, never over an input. */
    static void writeManifest(Names names, String name, int width, int height, int photos, double depthPixels, Double pixelMm, Path... inputs) {
        Map<String, Object> tree = Json.object("format", FORMAT, "version", 1.0, "name", name, "width", (double) width, "height", (double) height,
                "photos", (double) photos, "depthPixels", depthPixels, "pixelMm", pixelMm, "depthMm", pixelMm == null ? null : depthPixels * pixelMm,
                "normal", names.normal().getFileName().toString(), "heightMap", names.height().getFileName().toString(),
                "albedo", names.albedo().getFileName().toString(), "confidence", names.confidence().getFileName().toString(),
                "lights", names.lights().getFileName().toString());
        String text = Json.write(tree);
        AtomicFiles.write(names.manifest(), temp -> Files.writeString(temp, text, StandardCharsets.UTF_8), inputs);
    }

    /**
     * The capture in {@code folder} as a painting whose colour is the albedo and whose surface is measured.
     *
     * @throws BadInputException when the manifest is not one, or a map it names is missing or of another size
     */
    public static Painting open(Path folder) {
        Path manifest = folder.resolve(MANIFEST);
        Map<?, ?> m;
        try {
            Object tree = Json.read(Files.readString(manifest, StandardCharsets.UTF_8));
            if (!(tree instanceof Map<?, ?> map)) throw new BadInputException(manifest, "is not a JSON object");
            m = map;
        } catch (IOException e) {
            throw new BadInputException(manifest, "cannot read (" + e.getMessage() + ")", e);
        } catch (IllegalArgumentException e) {
            throw new BadInputException(manifest, "is not valid JSON (" + e.getMessage() + ")", e);
        }
        if (!FORMAT.equals(m.get("format"))) throw new BadInputException(manifest, "\"format\" must be \"" + FORMAT + "\", was " + m.get("format"));
        int width = (int) number(m, "width", manifest), height = (int) number(m, "height", manifest);
        Path normal = file(m, "normal", folder, manifest), heights = file(m, "heightMap", folder, manifest), albedo = file(m, "albedo", folder, manifest);
        for (Path f : List.of(normal, heights, albedo)) {
            int[] s = ImageFiles.size(f);
            if (s[0] != width || s[1] != height)
                throw new BadInputException(f, "is " + s[0] + "x" + s[1] + " but " + MANIFEST + " says the capture is " + width + "x" + height);
        }
        double depthPixels = m.get("depthPixels") instanceof Double d && d >= 0 ? d : 0;
        Double pixelMm = m.get("pixelMm") instanceof Double d && d > 0 ? d : null;
        int photos = m.get("photos") instanceof Double p ? p.intValue() : 0;
        String name = m.get("name") instanceof String s && !s.isBlank() ? s : folder.toAbsolutePath().normalize().getFileName().toString();
        List<Path> files = new ArrayList<>(List.of(folder, manifest, normal, heights, albedo));
        for (String key : List.of("confidence", "lights")) {
            if (m.get(key) instanceof String s && Files.isRegularFile(folder.resolve(s))) files.add(folder.resolve(s));
        }
        MeasuredSurface surface = new MeasuredSurface(() -> NormalMapFiles.read(normal, width, height, YAxis.UP),
                () -> HeightMapFiles.read(heights, width, height), depthPixels, pixelMm, photos);
        return Painting.ofMeasured(name, folder, files, width, height, () -> ImageFiles.read(albedo), surface);
    }

    private static double number(Map<?, ?> m, String key, Path manifest) {
        if (!(m.get(key) instanceof Double d) || !(d >= 1)) throw new BadInputException(manifest, "\"" + key + "\" must be a positive number, was " + m.get(key));
        return d;
    }

    private static Path file(Map<?, ?> m, String key, Path folder, Path manifest) {
        if (!(m.get(key) instanceof String s) || s.isBlank() || s.contains("/") || s.contains("\\"))
            throw new BadInputException(manifest, "\"" + key + "\" must name a file in the folder, was " + m.get(key));
        Path f = folder.resolve(s);
        if (!Files.isRegularFile(f)) throw new BadInputException(manifest, "names " + s + " as its " + key + ", which is not in " + folder);
        return f;
    }
}
