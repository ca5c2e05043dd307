package org.treps.io.capture;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import javax.imageio.IIOImage;
import javax.imageio.ImageIO;
import javax.imageio.ImageWriteParam;
import javax.imageio.ImageWriter;
import javax.imageio.stream.ImageOutputStream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.treps.capture.SphereLights;

/**
 * The sphere's lights from photos as a camera gives them, not as Cycles renders them: the Cycles set with seeded
 * sensor noise (shot noise, 2% of the signal's square root, in linear light) and saved as JPEG at quality 0.8 (4:2:0
 * chroma, ImageIO's encoder). No real photograph: what this shows is that noise and JPEG's blocks and ringing round
 * the highlight and the outline do not move them by more than the bar allows (docs/capture.md).
 */
class SpherePhotoNoiseTest {
    @TempDir Path dir;

    @Test
    void the_outline_and_the_lights_survive_sensor_noise_and_jpeg() throws Exception {
        CycleTruth t = CycleTruth.get();
        List<LpFile.Entry> truth = CycleTruth.entries("diffuse");
        Random noise = new Random(5);
        List<Path> jpegs = new ArrayList<>();
        for (LpFile.Entry e : truth) {
            Path f = dir.resolve(e.photo().getFileName().toString().replace(".png", ".jpg"));
            writeJpeg(noisy(ImageIO.read(e.photo().toFile()), noise, 0.02), f, 0.8f);
            jpegs.add(f);
        }
        LinearPhotos photos = new LinearPhotos(jpegs, LinearPhotos.Encoding.SRGB, Long.MAX_VALUE);
        SphereLights.Circle found = SphereLights.find(photos).orElseThrow();
        assertTrue(Math.hypot(found.cx() - t.sphere.cx(), found.cy() - t.sphere.cy()) < 1 && Math.abs(found.radius() - t.sphere.radius()) < 0.5,
                "found " + found + ", truth " + t.sphere);
        double worst = 0;
        for (int k = 0; k < truth.size(); k++) {
            double[] d = SphereLights.direction(photos.photo(k), t.width, t.height, found);
            LpFile.Entry e = truth.get(k);
            double len = Math.sqrt(e.x() * e.x() + e.y() * e.y() + e.z() * e.z());
            worst = Math.max(worst, Math.toDegrees(Math.acos(Math.min(1, (d[0] * e.x() + d[1] * e.y() + d[2] * e.z()) / len))));
        }
        assertTrue(worst <= 2, "worst light direction " + worst + "° from the noisy JPEGs");
    }

    private static BufferedImage noisy(BufferedImage img, Random rnd, double amount) {
        BufferedImage out = new BufferedImage(img.getWidth(), img.getHeight(), BufferedImage.TYPE_INT_RGB);
        for (int y = 0; y < img.getHeight(); y++)
            for (int x = 0; x < img.getWidth(); x++) {
                int p = img.getRGB(x, y), q = 0;
                for (int c = 0; c < 3; c++) {
                    double l = LinearPhotos.srgbToLinear(((p >> (16 - 8 * c)) & 0xFF) / 255.0);
                    l += rnd.nextGaussian() * amount * Math.sqrt(l + 0.01);
                    q |= (int) Math.round(LinearPhotos.linearToSrgb(l) * 255) << (16 - 8 * c);
                }
                out.setRGB(x, y, q);
            }
        return out;
    }

    private static void writeJpeg(BufferedImage img, Path f, float quality) throws Exception {
        ImageWriter w = ImageIO.getImageWritersByFormatName("jpeg").next();
        ImageWriteParam p = w.getDefaultWriteParam();
        p.setCompressionMode(ImageWriteParam.MODE_EXPLICIT);
        p.setCompressionQuality(quality);
        try (ImageOutputStream os = ImageIO.createImageOutputStream(Files.newOutputStream(f))) {
            w.setOutput(os);
            w.write(null, new IIOImage(img, null, null), p);
        } finally {
            w.dispose();
        }
    }
}
