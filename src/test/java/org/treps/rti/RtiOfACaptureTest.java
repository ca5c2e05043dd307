package org.treps.rti;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.treps.cli.Cli;
import org.treps.io.ImageFiles;
import org.treps.model.RgbaImage;

/**
 * {@code treps rti} of a capture folder lights the albedo in linear light, as render does: the PTM, read back by the
 * test's own RTIViewer-rule reader and relit at one of the capture's own lights, must resemble that Cycles photo,
 * and {@code --linear-light off} must write what rti wrote before linear light (docs/rti.md records the figures).
 */
class RtiOfACaptureTest {
    private static final Path SET = Path.of("src/test/resources/capture/diffuse");
    private static final double CX = 207.4, CY = 48.6, R = 38.4;   // the sphere, from the set's truth.txt; left out of the fit
    @TempDir static Path dir;
    static Path capture;

    @BeforeAll static void capture() {
        capture = dir.resolve("cap");
        Cli r = Cli.run("capture", SET.resolve("lights.lp").toString(), "--out-dir", capture.toString(), "--pixel-mm", "0.25",
                "--sphere", CX + "," + CY + "," + R);
        assertThat(r.code()).as(r.toString()).isZero();
    }

    @Test void aCapturesRtiResemblesAPhotoAtItsLightInLinearLightAndNotAsStored() throws Exception {
        List<String> lp = Files.readAllLines(SET.resolve("lights.lp"));
        String[] photo12 = lp.get(13).trim().split("\\s+");   // 12.png, 45 degrees up; not one of the dome's fitted directions
        RgbaImage photo = ImageFiles.read(SET.resolve(photo12[0]));
        double lu = Double.parseDouble(photo12[1]), lv = Double.parseDouble(photo12[2]);
        double on = psnrOffTheSphere(photo, new PtmReader(rti("default")).relight(lu, lv));
        double off = psnrOffTheSphere(photo, new PtmReader(rti("off", "--linear-light", "off")).relight(lu, lv));
        rti("hsh", "--format", "relight", "--type", "hsh");
        rti("hsh-off", "--format", "relight", "--type", "hsh", "--linear-light", "off");
        double hshOn = psnrOffTheSphere(photo, new RelightReader(dir.resolve("hsh")).relight(lu, lv));
        double hshOff = psnrOffTheSphere(photo, new RelightReader(dir.resolve("hsh-off")).relight(lu, lv));
        assertThat(on).as("PTM in linear light, the default for a capture (docs/rti.md: 34.2 dB)").isGreaterThan(30);
        assertThat(off).as("PTM lit as stored, the sRGB albedo times n.l (docs/rti.md: 18.6 dB)").isLessThan(25);
        assertThat(hshOn).as("HSH Relight folder in linear light (docs/rti.md: 44.3 dB)").isGreaterThan(40);
        assertThat(hshOff).as("HSH Relight folder lit as stored (docs/rti.md: 20.0 dB)").isLessThan(25);
    }

    /** Before linear light rti lit every colour as stored; a capture's albedo and normals given as plain maps still are. */
    @Test void linearLightOffWritesWhatRtiWroteBefore() throws Exception {
        Path off = rti("off", "--linear-light", "off");
        Path plainDir = dir.resolve("plain");
        Cli r = Cli.run("rti", "--colour", capture.resolve("lights_albedo.png").toString(),
                "--normal", capture.resolve("lights_normal_gl.png").toString(), "--out", plainDir.toString());
        assertThat(r.code()).as(r.toString()).isZero();
        assertThat(Files.readAllBytes(off)).isEqualTo(Files.readAllBytes(plainDir.resolve("lights_albedo.ptm")));
        assertThat(Files.readAllBytes(off)).as("the switch changes the file").isNotEqualTo(Files.readAllBytes(rti("on", "--linear-light", "on")));
    }

    /** {@code treps rti CAPTURE --out DIR/sub OPTIONS}, once: the .ptm it writes (a PTM export's). */
    private static Path rti(String sub, String... options) {
        Path out = dir.resolve(sub);
        if (Files.exists(out)) return out.resolve("cap.ptm");   // the other test wrote it already
        List<String> args = new ArrayList<>(List.of("rti", capture.toString(), "--out", out.toString()));
        args.addAll(List.of(options));
        Cli r = Cli.run(args.toArray(String[]::new));
        assertThat(r.code()).as(r.toString()).isZero();
        return out.resolve("cap.ptm");
    }

    /** PSNR (8-bit RGB) over the pixels off the sphere, whose albedo and normals the capture does not fit. */
    private static double psnrOffTheSphere(RgbaImage expected, RgbaImage actual) {
        double ss = 0;
        long n = 0;
        for (int y = 0; y < expected.height(); y++)
            for (int x = 0; x < expected.width(); x++) {
                if (Math.hypot(x + 0.5 - CX, y + 0.5 - CY) <= R * 1.1) continue;
                int a = expected.argb(x, y), b = actual.argb(x, y);
                for (int s = 0; s <= 16; s += 8) { double d = (a >> s & 0xff) - (b >> s & 0xff); ss += d * d; }
                n += 3;
            }
        return 10 * Math.log10(255.0 * 255.0 / (ss / n));
    }
}
