package org.treps.rti;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.stream.IntStream;
import javax.imageio.ImageIO;
import org.treps.io.AtomicFolders;
import org.treps.io.Json;
import org.treps.model.BadInputException;
import org.treps.model.RgbaImage;
import org.treps.render.Light;

/**
 * A Relight folder as OpenLIME reads it (docs/rti.md): info.json and plane_0.jpg, plane_1.jpg, …, where
 * plane_j holds planes 3j..3j+2 in R, G, B, top row first. A plane's value v is stored as the byte
 * {@code round(255 · (v / scale + bias))}; OpenLIME decodes {@code (byte/255 − bias) · scale}.
 */
public final class RelightFolder {
    public static final String INFO = "info.json";
    public static final int QUALITY = 97;

    private final RtiFit.Result fit;
    private final List<Light> lights;
    private final double[] scale, bias;

    /** @param lights the directions the fit was made from, recorded in info.json */
    public RelightFolder(RtiFit.Result fit, List<Light> lights) {
        this.fit = fit;
        this.lights = List.copyOf(lights);
        int planes = fit.planes().length;
        scale = new double[planes];
        bias = new double[planes];
        for (int p = 0; p < planes; p++) {
            if (fit.colour() == RtiFit.Colour.LRGB && p < 3) {   // the colour plane: values 0..1 as they are
                scale[p] = 1;
                continue;
            }
            double min = Double.MAX_VALUE, max = -Double.MAX_VALUE;
            for (float v : fit.planes()[p]) { min = Math.min(min, v); max = Math.max(max, v); }
            scale[p] = Math.max(max - min, 1e-6);
            bias[p] = -min / scale[p];
        }
    }

    public static String planeName(int j) { return "plane_" + j + ".jpg"; }

    public int nplanes() { return scale.length; }

    public int jpegs() { return (nplanes() + 2) / 3; }

    public String colorspace() { return fit.colour() == RtiFit.Colour.LRGB ? "lrgb" : "rgb"; }

    /** What a Relight folder holds: the files an earlier export of any size wrote, and nothing else. */
    public static final AtomicFolders.Kind KIND = new AtomicFolders.Kind("Relight export",
            n -> n.equals(INFO) || n.matches("plane_\\d+\\.jpg"));

    /**
     * Writes info.json and the planes as one folder swapped in whole ({@link AtomicFolders}): a viewer never finds
     * the new info.json over old planes, and no plane of an earlier export with more planes is left behind.
     */
    public void write(Path dir, Path... inputs) {
        AtomicFolders.write(dir, KIND, folder -> {
            for (int j = 0; j < jpegs(); j++) JpegPlanes.write(planeImage(j), folder.resolve(planeName(j)), QUALITY);
            Files.writeString(folder.resolve(INFO), infoJson(), StandardCharsets.UTF_8);
        }, inputs);
    }

    private BufferedImage planeImage(int j) {
        int w = fit.width(), h = fit.height();
        int[] argb = new int[w * h];
        IntStream.range(0, h).parallel().forEach(y -> {
            for (int i = y * w; i < (y + 1) * w; i++) {
                int rgb = 0;
                for (int c = 0; c < 3; c++) {
                    int p = 3 * j + c;
                    double t = p < nplanes() ? fit.planes()[p][i] / scale[p] + bias[p] : 0;
                    rgb = rgb << 8 | Psnr.toByte(t);
                }
                argb[i] = rgb;
            }
        });
        BufferedImage image = new BufferedImage(w, h, BufferedImage.TYPE_INT_RGB);
        image.setRGB(0, 0, w, h, argb, 0, w);
        return image;
    }

    /** OpenLIME's info.json: the size, the basis, the planes' count and quality, the lights (x, y, z each) and each plane's scale and bias. */
    String infoJson() {
        List<Double> flatLights = new ArrayList<>();
        for (Light l : lights) {
            flatLights.add(sevenDigits(l.x()));
            flatLights.add(sevenDigits(l.y()));
            flatLights.add(sevenDigits(l.z()));
        }
        return Json.write(Json.object(
                "width", fit.width(),
                "height", fit.height(),
                "format", "jpg",
                "type", fit.basis().cliName(),
                "colorspace", colorspace(),
                "nplanes", nplanes(),
                "quality", QUALITY,
                "lights", flatLights,
                "materials", List.of(Json.object("scale", sevenDigits(scale), "bias", sevenDigits(bias)))));
    }

    private static double[] sevenDigits(double[] v) {
        double[] out = new double[v.length];
        for (int i = 0; i < v.length; i++) out[i] = sevenDigits(v[i]);
        return out;
    }

    /** Seven significant digits, as the file has always held them: the 8-bit planes need no more. */
    private static double sevenDigits(double v) { return Double.parseDouble(String.format(Locale.ROOT, "%.7g", v)); }

    /**
     * The folder's planes as written (JPEG losses included) relit by directional light {@code l}, the way
     * OpenLIME's shader combines them; for the PSNR report.
     */
    public RgbaImage relightWritten(Path dir, Light l) {
        int w = fit.width(), h = fit.height();
        float[][] planes = new float[nplanes()][w * h];
        for (int j = 0; j < jpegs(); j++) {
            BufferedImage image;
            try {
                image = ImageIO.read(dir.resolve(planeName(j)).toFile());
            } catch (IOException e) {
                throw new BadInputException(dir.resolve(planeName(j)), "cannot read back the plane just written: " + e.getMessage(), e);
            }
            int[] argb = image.getRGB(0, 0, w, h, null, 0, w);
            for (int c = 0; c < 3 && 3 * j + c < nplanes(); c++) {
                int p = 3 * j + c, shift = 16 - 8 * c;
                for (int i = 0; i < argb.length; i++) planes[p][i] = (float) (((argb[i] >> shift & 0xff) / 255.0 - bias[p]) * scale[p]);
            }
        }
        return new RtiFit.Result(fit.basis(), fit.colour(), w, h, planes).relight(l);
    }
}
