package org.treps.rti;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.treps.model.BadInputException;
import org.treps.model.NormalMap;
import org.treps.model.Progress;
import org.treps.model.RgbaImage;
import org.treps.render.Light;
import org.treps.render.Lighting;
import org.treps.render.Shading;
import org.treps.render.reference.ReferenceRenderer;

/**
 * {@code treps rti}: lights a surface from a dome of directions, diffuse only, fits an RTI basis per pixel and
 * writes it for RTIViewer (PTM) or OpenLIME (Relight folder). The images are the CPU reference renderer's,
 * which is exactly what {@code treps render --shader phong --specular 0 --ambient 0 --diffuse 1 --shadows off --occlusion off --light-dir}
 * gives (docs/rti.md), in linear light when render would use it (a capture's albedo).
 */
public final class RtiExport {
    /** The directions the PSNR report checks, none of them a fitted one. */
    public static final int HELD_OUT = 4;

    public enum Format {
        PTM("ptm"), RELIGHT("relight");

        private final String cliName;

        Format(String cliName) { this.cliName = cliName; }

        public static Format parse(String name) {
            for (Format f : values()) if (f.cliName.equalsIgnoreCase(name.trim())) return f;
            throw new BadInputException("--format '" + name + "': use ptm or relight");
        }
    }

    /** What was written, and how well the written file relights at the held-out directions. */
    public record Report(List<Path> files, List<Light> heldOut, double[] psnr) {
        public double worstPsnr() {
            double w = Double.POSITIVE_INFINITY;
            for (double p : psnr) w = Math.min(w, p);
            return w;
        }
    }

    private RtiExport() {}

    /** The lighting of RTI's images: one white directional light, diffuse 1, no ambient, no highlight, the colour lit as stored. */
    public static Lighting diffuseOnly(Light direction) {
        return diffuseOnly(direction, false);
    }

    /** As {@link #diffuseOnly(Light)}, in linear light or not (Lighting#linearLight: on for a capture's albedo, as render). */
    public static Lighting diffuseOnly(Light direction, boolean linearLight) {
        return Lighting.defaults().withLight(direction).withMaterial(0, 1, 0, Lighting.defaults().shininess()).withLinearLight(linearLight);
    }

    /**
     * The exact image under {@code direction}: the CPU reference renderer with {@link #diffuseOnly}
     * ({@link DiffuseImages} computes the same pixels faster).
     */
    public static RgbaImage exact(RgbaImage colour, NormalMap normals, Light direction) {
        return exact(colour, normals, direction, false);
    }

    /** As {@link #exact(RgbaImage, NormalMap, Light)}, in linear light or not. */
    public static RgbaImage exact(RgbaImage colour, NormalMap normals, Light direction, boolean linearLight) {
        return ReferenceRenderer.render(colour, normals, Shading.PHONG, diffuseOnly(direction, linearLight));
    }

    /**
     * Renders (the colour lit as stored), fits and writes; {@code name} names the .ptm file (ignored for a Relight folder).
     * @param inputs files the outputs must never replace
     */
    public static Report run(RgbaImage colour, NormalMap normals, Format format, RtiBasis basis, int lightCount,
                             Path dir, String name, Path... inputs) {
        return run(colour, normals, false, format, basis, lightCount, dir, name, Progress.NONE, inputs);
    }

    /**
     * As {@link #run(RgbaImage, NormalMap, Format, RtiBasis, int, Path, String, Path...)}; the images are lit in linear
     * light when {@code linearLight} ({@link #diffuseOnly(Light, boolean)}), and {@code fitProgress} hears the fit's rows.
     */
    public static Report run(RgbaImage colour, NormalMap normals, boolean linearLight, Format format, RtiBasis basis, int lightCount,
                             Path dir, String name, Progress fitProgress, Path... inputs) {
        if (lightCount < LightDome.MIN_LIGHTS)
            throw new BadInputException("--lights " + lightCount + ": need at least " + LightDome.MIN_LIGHTS);
        if (format == Format.PTM && basis != RtiBasis.PTM)
            throw new BadInputException("--format ptm holds a PTM fit only; use --format relight for --type " + basis.cliName());
        if (Files.exists(dir) && !Files.isDirectory(dir)) throw new BadInputException(dir, "--out must be a folder, this is a file");
        List<Light> lights = LightDome.lights(lightCount);
        RtiFit.Colour colourModel = basis == RtiBasis.PTM ? RtiFit.Colour.LRGB : RtiFit.Colour.RGB;
        DiffuseImages images = new DiffuseImages(colour, normals, linearLight);
        RtiFit.Result fit = RtiFit.fit(basis, colourModel, lights, new RtiFit.Rows() {
            @Override public int width() { return images.width(); }
            @Override public int height() { return images.height(); }
            @Override public void row(int light, int y, int[] out) { images.row(lights.get(light), y, out); }
        }, fitProgress);
        List<Light> heldOut = LightDome.heldOut(HELD_OUT);
        double[] psnr = new double[heldOut.size()];
        List<Path> files = new ArrayList<>();
        if (format == Format.PTM) {
            PtmFile ptm = PtmFile.of(fit);
            Path file = dir.resolve(name + ".ptm");
            ptm.write(file, inputs);
            files.add(file);
            for (int i = 0; i < psnr.length; i++) psnr[i] = Psnr.of(images.image(heldOut.get(i)), ptm.relight(heldOut.get(i)));
        } else {
            RelightFolder folder = new RelightFolder(fit, lights);
            folder.write(dir, inputs);
            for (int j = 0; j < folder.jpegs(); j++) files.add(dir.resolve(RelightFolder.planeName(j)));
            files.add(dir.resolve(RelightFolder.INFO));
            for (int i = 0; i < psnr.length; i++)
                psnr[i] = Psnr.of(images.image(heldOut.get(i)), folder.relightWritten(dir, heldOut.get(i)));
        }
        return new Report(files, heldOut, psnr);
    }
}
