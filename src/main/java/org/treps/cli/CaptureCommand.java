package org.treps.cli;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.Locale;
import java.util.concurrent.Callable;
import org.treps.capture.Flatten;
import org.treps.io.capture.CaptureJob;
import org.treps.io.capture.LinearPhotos;
import org.treps.model.BadInputException;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

/**
 * {@code treps capture LIGHTS.lp|FOLDER ...}: normals, height, albedo and confidence of a real painting from photos
 * under moving light (docs/capture.md). Parses and prints; the work is {@link CaptureJob}'s.
 */
@Command(name = "capture", mixinStandardHelpOptions = true,
        description = {"Measure a painted surface from photos under a moving light (photometric stereo): normals, height, albedo, confidence.",
                "The lights come from an LP file (RTIBuilder/Relight) or, with --sphere, from the highlight on a glossy sphere in every photo.",
                "A folder written with --out-dir is a painting: info, build, mesh, render, rti, web, view and kiosk open it."})
public final class CaptureCommand implements Callable<Integer> {
    @Parameters(paramLabel = "LIGHTS.lp|FOLDER", description = "An LP file (count, then FILE lx ly lz a line), or a folder of photos with --sphere.")
    Path input;

    @Option(names = "--normal", paramLabel = "N.png", description = "The normal map to write (RGB = (n+1)/2, green up).")
    Path normal;

    @Option(names = "--height", paramLabel = "H.png", description = "The height map to write (gray, 0..1 over the relief depth).")
    Path height;

    @Option(names = "--albedo", paramLabel = "A.png", description = "The albedo to write (sRGB colour, per channel).")
    Path albedo;

    @Option(names = "--confidence", paramLabel = "C.png", description = "The confidence map to write (gray, 0..1).")
    Path confidence;

    @Option(names = "--out-dir", paramLabel = "DIR",
            description = "Write NAME_normal_gl.png, NAME_height.png, NAME_albedo.png, NAME_confidence.png, NAME.lp and capture.json into DIR: a painting.")
    Path outDir;

    @Option(names = "--sphere", paramLabel = "auto|X,Y,R",
            description = "Find the lights from a glossy sphere in the photos: found automatically, or centred at X,Y with radius R (pixels).")
    String sphere;

    @Option(names = "--pixel-mm", paramLabel = "P", description = "The size of one pixel on the canvas in mm: records the relief's depth in mm.")
    Double pixelMm;

    @Option(names = "--bits", paramLabel = "8|16", defaultValue = "16", description = "Bits a sample of every map written (default: ${DEFAULT-VALUE}).")
    int bits;

    @Option(names = "--flatten", paramLabel = "none|plane|quadratic", defaultValue = "plane",
            description = "What low-frequency bend to take out of the height (default: ${DEFAULT-VALUE}).")
    String flatten;

    @Option(names = "--photos", paramLabel = "srgb|linear", defaultValue = "srgb",
            description = "How the photos encode light: sRGB (cameras, JPEG, most 16-bit exports) or linear (default: ${DEFAULT-VALUE}).")
    String photos;

    @Spec CommandSpec spec;

    @Override public Integer call() {
        CommandLine cl = spec.commandLine();
        CaptureJob.Settings settings = CaptureJob.Settings.defaults()
                .withSphere(parseSphere(cl)).withPixelMm(pixelMm).withBits(bits)
                .withFlatten(parseEnum(cl, "--flatten", flatten, Flatten.class))
                .withEncoding(parseEnum(cl, "--photos", photos, LinearPhotos.Encoding.class));
        CaptureJob.Plan plan = CaptureJob.plan(input, settings, new CaptureJob.Outputs(normal, height, albedo, confidence, outDir));
        CaptureJob.Result r;
        try (ConsoleProgress progress = new ConsoleProgress("capture " + plan.name() + " (photos read)")) {
            r = CaptureJob.run(plan, progress, () -> false);
        }
        PrintWriter o = cl.getOut();
        int n = r.maps().width() * r.maps().height();
        int confident = 0;
        for (float c : r.maps().confidence()) if (c >= 0.5f) confident++;
        o.printf(Locale.ROOT, "%s: %d photos of %dx%d (%s), lights at %.0f-%.0f degrees elevation%n", plan.name(), plan.photos().size(),
                r.maps().width(), r.maps().height(), r.photosHeld() ? "held decoded" : "streamed", minElevation(r), maxElevation(r));
        o.printf(Locale.ROOT, "fit %.2f s, integrate %.2f s, write %.2f s; confidence >= 0.5 on %.1f%% of the pixels%n",
                r.fitSeconds(), r.integrateSeconds(), r.writeSeconds(), 100.0 * confident / n);
        o.printf(Locale.ROOT, "relief depth: %.2f pixels%s%n", r.depthPixels(), r.depthMm() == null ? " (give --pixel-mm for mm)" : String.format(Locale.ROOT, " = %.3f mm", r.depthMm()));
        for (Path f : r.written()) o.println("wrote " + f);
        o.flush();
        return Main.OK;
    }

    private static double minElevation(CaptureJob.Result r) {
        double m = 90;
        for (int k = 0; k < r.lights().count(); k++) m = Math.min(m, r.lights().elevationDegrees(k));
        return m;
    }

    private static double maxElevation(CaptureJob.Result r) {
        double m = -90;
        for (int k = 0; k < r.lights().count(); k++) m = Math.max(m, r.lights().elevationDegrees(k));
        return m;
    }

    private CaptureJob.Sphere parseSphere(CommandLine cl) {
        if (sphere == null) return null;
        if (sphere.equalsIgnoreCase("auto")) return CaptureJob.Sphere.AUTO;
        String[] f = sphere.split(",");
        try {
            if (f.length == 3) return CaptureJob.Sphere.at(Double.parseDouble(f[0].strip()), Double.parseDouble(f[1].strip()), Double.parseDouble(f[2].strip()));
        } catch (NumberFormatException | BadInputException e) {
            throw new CommandLine.ParameterException(cl, "--sphere: " + (e instanceof BadInputException ? e.getMessage() : "X,Y,R must be numbers, was " + sphere));
        }
        throw new CommandLine.ParameterException(cl, "--sphere must be auto or X,Y,R (centre and radius in pixels), was " + sphere);
    }

    private static <E extends Enum<E>> E parseEnum(CommandLine cl, String option, String value, Class<E> type) {
        try {
            return Enum.valueOf(type, value.toUpperCase(Locale.ROOT));
        } catch (IllegalArgumentException e) {
            throw new CommandLine.ParameterException(cl, option + " must be one of " + java.util.Arrays.toString(type.getEnumConstants()).toLowerCase(Locale.ROOT) + ", was " + value);
        }
    }
}
