package org.treps.io.capture;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.function.BooleanSupplier;
import java.util.stream.Stream;
import org.treps.capture.CaptureMaps;
import org.treps.capture.Flatten;
import org.treps.capture.LightSet;
import org.treps.capture.NormalIntegrator;
import org.treps.capture.PhotometricFit;
import org.treps.capture.SphereLights;
import org.treps.io.ImageFiles;
import org.treps.io.InputFiles;
import org.treps.io.PngEncoder;
import org.treps.io.maps.HeightMapFiles;
import org.treps.io.maps.NormalMapFiles;
import org.treps.model.BadInputException;
import org.treps.model.HeightMap;
import org.treps.model.Progress;
import org.treps.model.YAxis;

/**
 * A capture from start to files, as `treps capture` and the GUI's dialog run it: {@link #plan} reads the light
 * file (or the folder of photos), checks every input and output before anything is decoded; {@link #run} finds
 * the lights on the sphere when asked, fits, integrates and writes. Nothing is written when an input is bad.
 */
public final class CaptureJob {
    /** The photo names a folder of photos is read from. */
    private static final List<String> PHOTO_EXTENSIONS = List.of(".png", ".jpg", ".jpeg", ".tif", ".tiff");

    private CaptureJob() {}

    /** Where the lights come from when not from an LP file: a glossy sphere, found or given. */
    public record Sphere(boolean auto, double cx, double cy, double radius) {
        public static final Sphere AUTO = new Sphere(true, 0, 0, 0);
        public static Sphere at(double cx, double cy, double radius) {
            if (!(radius > 2)) throw new BadInputException("--sphere radius must be above 2 pixels, was " + radius);
            return new Sphere(false, cx, cy, radius);
        }
    }

    /** The files to write; any may be null, {@code outDir} writes all of them under the capture's name. */
    public record Outputs(Path normal, Path height, Path albedo, Path confidence, Path outDir) {
        public boolean any() { return normal != null || height != null || albedo != null || confidence != null || outDir != null; }
    }

    /**
     * @param sphere     null: the lights are the LP file's
     * @param pixelMm    the size of a pixel on the canvas, or null when unknown (the depth is then in pixels only)
     * @param bits       8 or 16, for every map written
     * @param cacheBytes the most the decoded photos may take in memory ({@link LinearPhotos})
     */
    public record Settings(Sphere sphere, Double pixelMm, int bits, Flatten flatten, LinearPhotos.Encoding encoding, long cacheBytes) {
        public Settings {
            if (bits != 8 && bits != 16) throw new BadInputException("--bits must be 8 or 16, was " + bits);
            if (pixelMm != null && !(pixelMm > 0 && Double.isFinite(pixelMm))) throw new BadInputException("--pixel-mm must be above 0, was " + pixelMm);
        }

        /** 16 bits, plane flattening, sRGB photos, the decoded set held when it takes under a third of the heap. */
        public static Settings defaults() {
            return new Settings(null, null, 16, Flatten.PLANE, LinearPhotos.Encoding.SRGB, Runtime.getRuntime().maxMemory() / 3);
        }

        public Settings withSphere(Sphere s) { return new Settings(s, pixelMm, bits, flatten, encoding, cacheBytes); }
        public Settings withPixelMm(Double p) { return new Settings(sphere, p, bits, flatten, encoding, cacheBytes); }
        public Settings withBits(int b) { return new Settings(sphere, pixelMm, b, flatten, encoding, cacheBytes); }
        public Settings withFlatten(Flatten f) { return new Settings(sphere, pixelMm, bits, f, encoding, cacheBytes); }
        public Settings withEncoding(LinearPhotos.Encoding e) { return new Settings(sphere, pixelMm, bits, flatten, e, cacheBytes); }
        public Settings withCacheBytes(long c) { return new Settings(sphere, pixelMm, bits, flatten, encoding, c); }
    }

    /** A checked capture, ready to run: its photos, the LP lights (null in sphere mode), its name and outputs. */
    public record Plan(Path input, String name, List<Path> photos, List<LpFile.Entry> lpLights, Settings settings, Outputs outputs, InputFiles inputs) {
        /** The lights to show before the fit: the LP file's, or none yet in sphere mode. */
        public LightSet knownLights() {
            return lpLights == null ? null : LightSet.of(lpLights.stream().map(LpFile.Entry::direction).toList());
        }
    }

    /** What a run gave and wrote. */
    public record Result(CaptureMaps maps, HeightMap height, double depthPixels, Double depthMm, LightSet lights, List<Path> written,
            boolean photosHeld, double fitSeconds, double integrateSeconds, double writeSeconds) {}

    /**
     * @param input an LP file, or a folder of photos (then {@code settings.sphere()} is required)
     * @throws BadInputException for a bad light file, missing or mismatched photos, no output, an output onto an input
     */
    public static Plan plan(Path input, Settings settings, Outputs outputs) {
        if (!outputs.any()) throw new BadInputException("give at least one of --normal, --height, --albedo, --confidence or --out-dir");
        List<Path> photos;
        List<LpFile.Entry> lp = null;
        String name;
        if (Files.isDirectory(input)) {
            if (settings.sphere() == null)
                throw new BadInputException(input, "is a folder of photos: give --sphere auto (or X,Y,R) to find the lights, or give the folder's LP file");
            photos = photosIn(input);
            name = input.toAbsolutePath().normalize().getFileName().toString();
        } else {
            lp = LpFile.read(input);
            photos = lp.stream().map(LpFile.Entry::photo).toList();
            String file = input.getFileName().toString();
            name = file.contains(".") ? file.substring(0, file.lastIndexOf('.')) : file;
            if (settings.sphere() == null) {
                try {
                    LightSet.of(lp.stream().map(LpFile.Entry::direction).toList());
                } catch (IllegalArgumentException e) {
                    throw new BadInputException(input, e.getMessage());
                }
            }
        }
        if (photos.size() < 3)
            throw new BadInputException(input, "photometric stereo needs at least 3 photos under different lights, found " + photos.size());
        InputFiles inputs = InputFiles.of(input).and(photos.toArray(new Path[0]));
        for (Path o : targets(name, outputs)) inputs.refuse(o);
        return new Plan(input, name, photos, lp, settings, outputs, inputs);
    }

    private static List<Path> targets(String name, Outputs o) {
        List<Path> t = new ArrayList<>();
        for (Path p : new Path[] {o.normal(), o.height(), o.albedo(), o.confidence()}) if (p != null) t.add(p);
        if (o.outDir() != null) t.addAll(CaptureFolder.Names.of(o.outDir(), name).all());
        return t;
    }

    private static List<Path> photosIn(Path folder) {
        try (Stream<Path> s = Files.list(folder)) {
            return s.filter(Files::isRegularFile).filter(p -> {
                String n = p.getFileName().toString().toLowerCase(Locale.ROOT);
                return PHOTO_EXTENSIONS.stream().anyMatch(n::endsWith) && !n.startsWith(".");
            }).sorted().toList();
        } catch (IOException e) {
            throw new BadInputException(folder, "cannot list the photos (" + e.getMessage() + ")", e);
        }
    }

    /**
     * Decodes, fits, integrates and writes.
     *
     * @param progress hears the photos read, over every pass of the fit
     * @throws java.util.concurrent.CancellationException when {@code cancelled} turns true; nothing is written then
     */
    public static Result run(Plan plan, Progress progress, BooleanSupplier cancelled) {
        Settings s = plan.settings();
        LinearPhotos photos = new LinearPhotos(plan.photos(), s.encoding(), s.cacheBytes());
        long t0 = System.nanoTime();
        LightSet lights;
        boolean[] excluded = null;
        List<LpFile.Entry> used;
        if (s.sphere() != null && plan.lpLights() != null) {
            // an LP file and a sphere: the lights stay the file's, the sphere is only kept out of the fit
            SphereLights.Circle circle = circleOf(s.sphere(), photos, plan);
            lights = plan.knownLights();
            used = plan.lpLights();
            excluded = circle.mask(photos.width(), photos.height(), SPHERE_MARGIN);
        } else if (s.sphere() != null) {
            SphereLights.Circle circle = circleOf(s.sphere(), photos, plan);
            List<double[]> dirs = new ArrayList<>();
            for (int k = 0; k < photos.count(); k++) {
                if (cancelled.getAsBoolean()) throw new java.util.concurrent.CancellationException("capture cancelled");
                double[] d = SphereLights.direction(photos.photo(k), photos.width(), photos.height(), circle);
                if (d == null) throw new BadInputException(plan.photos().get(k), "no highlight on the sphere at " + circle + "; is the lamp in front of the canvas?");
                dirs.add(d);
            }
            try {
                lights = LightSet.of(dirs);
            } catch (IllegalArgumentException e) {
                throw new BadInputException(plan.input(), "the lights found on the sphere: " + e.getMessage());
            }
            excluded = circle.mask(photos.width(), photos.height(), SPHERE_MARGIN);
            used = new ArrayList<>();
            for (int k = 0; k < dirs.size(); k++) used.add(new LpFile.Entry(plan.photos().get(k), dirs.get(k)[0], dirs.get(k)[1], dirs.get(k)[2]));
        } else {
            lights = plan.knownLights();
            used = plan.lpLights();
        }
        CaptureMaps maps = PhotometricFit.fit(photos, lights, excluded, progress, cancelled);
        long t1 = System.nanoTime();
        int w = maps.width(), h = maps.height();
        float[] weight = new float[w * h];
        for (int i = 0; i < weight.length; i++) weight[i] = maps.confidence()[i] > 0 ? 1 : 0;
        double[] z = NormalIntegrator.integrate(maps.normals(), weight);
        s.flatten().apply(z, w, h, weight);
        double[] range = java.util.stream.IntStream.range(0, h).parallel().mapToObj(y -> {
            double l = Double.POSITIVE_INFINITY, u = Double.NEGATIVE_INFINITY;
            for (int i = y * w; i < (y + 1) * w; i++) if (weight[i] > 0) { l = Math.min(l, z[i]); u = Math.max(u, z[i]); }
            return new double[] {l, u};
        }).reduce((p, q) -> new double[] {Math.min(p[0], q[0]), Math.max(p[1], q[1])}).orElseThrow();
        double lo = range[0], hi = range[1];
        if (!(hi > lo)) { lo = 0; hi = 1; }
        float[] h01 = new float[w * h];
        double low = lo, span = hi - lo;
        java.util.stream.IntStream.range(0, h).parallel().forEach(y -> {
            for (int i = y * w; i < (y + 1) * w; i++) h01[i] = (float) Math.max(0, Math.min(1, (z[i] - low) / span));
        });
        HeightMap height = new HeightMap(w, h, h01);
        double depthPixels = hi - lo;
        Double depthMm = s.pixelMm() == null ? null : depthPixels * s.pixelMm();
        long t2 = System.nanoTime();
        if (cancelled.getAsBoolean()) throw new java.util.concurrent.CancellationException("capture cancelled");
        List<Path> written = write(plan, maps, height, depthPixels, used);
        long t3 = System.nanoTime();
        return new Result(maps, height, depthPixels, depthMm, lights, written, photos.cached(), (t1 - t0) / 1e9, (t2 - t1) / 1e9, (t3 - t2) / 1e9);
    }

    /** The sphere and a ring round it (its outline is found to a pixel or two) are left out of the fit. */
    static final double SPHERE_MARGIN = 1.1;

    private static SphereLights.Circle circleOf(Sphere sphere, LinearPhotos photos, Plan plan) {
        SphereLights.Circle c = sphere.auto()
                ? SphereLights.find(photos).orElseThrow(() -> new BadInputException(plan.input(),
                        "no glossy sphere found in the photos; give its centre and radius with --sphere X,Y,R"))
                : new SphereLights.Circle(sphere.cx(), sphere.cy(), sphere.radius());
        if (c.cx() - c.radius() < 0 || c.cy() - c.radius() < 0 || c.cx() + c.radius() > photos.width() || c.cy() + c.radius() > photos.height())
            throw new BadInputException(plan.input(), "the sphere " + c + " does not lie inside the " + photos.width() + "x" + photos.height() + " photos");
        return c;
    }

    private static List<Path> write(Plan plan, CaptureMaps maps, HeightMap height, double depthPixels, List<LpFile.Entry> used) {
        Settings s = plan.settings();
        Outputs o = plan.outputs();
        Path[] in = plan.inputs().toArray();
        int bits = s.bits();
        List<Path> written = new ArrayList<>();
        HeightMap confidence = new HeightMap(maps.width(), maps.height(), maps.confidence().clone());
        // the maps are written side by side: each file's pixels are converted on one thread before its bands deflate
        // in parallel, so one file at a time left a core idle for a third of the writing
        List<Runnable> writes = new ArrayList<>();
        if (o.normal() != null) { writes.add(() -> NormalMapFiles.write(maps.normals(), o.normal(), YAxis.UP, bits, in)); written.add(o.normal()); }
        if (o.height() != null) { writes.add(() -> HeightMapFiles.write(height, o.height(), bits, in)); written.add(o.height()); }
        if (o.albedo() != null) { writes.add(() -> writeAlbedo(maps, o.albedo(), bits, in)); written.add(o.albedo()); }
        if (o.confidence() != null) { writes.add(() -> HeightMapFiles.write(confidence, o.confidence(), bits, in)); written.add(o.confidence()); }
        CaptureFolder.Names n = o.outDir() == null ? null : CaptureFolder.Names.of(o.outDir(), plan.name());
        if (n != null) {
            writes.add(() -> NormalMapFiles.write(maps.normals(), n.normal(), YAxis.UP, bits, in));
            writes.add(() -> HeightMapFiles.write(height, n.height(), bits, in));
            writes.add(() -> writeAlbedo(maps, n.albedo(), bits, in));
            writes.add(() -> HeightMapFiles.write(confidence, n.confidence(), bits, in));
        }
        writes.parallelStream().forEach(Runnable::run);
        if (n != null) {
            LpFile.write(n.lights(), used, in);
            CaptureFolder.writeManifest(n, plan.name(), maps.width(), maps.height(), used.size(), depthPixels, s.pixelMm(), in);
            written.addAll(n.all());
        }
        return written;
    }

    /** The albedo as an sRGB colour image (clipped at 1), 8 or 16 bits a channel. */
    static void writeAlbedo(CaptureMaps maps, Path target, int bits, Path... inputs) {
        int n = maps.width() * maps.height(), bytes = bits / 8;
        byte[] samples = new byte[3 * n * bytes];
        float[] a = maps.albedo();
        SrgbQuantizer quantizer = new SrgbQuantizer(bits);
        java.util.stream.IntStream.range(0, maps.height()).parallel().forEach(y -> {
            for (int i = 3 * y * maps.width(), end = i + 3 * maps.width(); i < end; i++) {
                int q = quantizer.code(a[i]);
                if (bytes == 1) {
                    samples[i] = (byte) q;
                } else {
                    samples[2 * i] = (byte) (q >> 8);
                    samples[2 * i + 1] = (byte) q;
                }
            }
        });
        ImageFiles.writePng(new PngEncoder.Pixels(maps.width(), maps.height(), 3, bytes, samples), java.util.Map.of(), target, inputs);
    }
}
