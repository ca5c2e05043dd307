package org.treps.rti;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.treps.model.RgbaImage;
import org.treps.render.Light;

/**
 * The exports read back by the test code's own readers (not the writers') and relit at directions the fit
 * never saw, against the exact render: issue 13 asks for at least 30 dB on the sample.
 */
class RtiExportTest {
    private static final double MIN_PSNR = 30;
    /** "About 1": the sample's largest is 1.29 (docs/rti.md). */
    private static final double MAX_SCALE = 1.5;

    @TempDir Path dir;

    @Test void ptmFileRelightsTheSampleAtHeldOutDirections() throws IOException {
        RtiSurfaces.Surface s = RtiSurfaces.sample();
        RtiExport.Report report = RtiExport.run(s.colour(), s.normals(), RtiExport.Format.PTM, RtiBasis.PTM, 48, dir, "sample");
        PtmReader ptm = new PtmReader(dir.resolve("sample.ptm"));
        assertThat(ptm.sawCarriageReturn).isFalse();
        assertThat(ptm.width).isEqualTo(1024);
        assertThat(ptm.height).isEqualTo(768);
        // issue 13: in 0..255 units the scales are about 1 (never below: RTIViewer truncates, so a finer step is lost;
        // above 1 only where a coefficient spans more than 255 levels; the sample's are 1.00 to 1.29), and each
        // coefficient's range includes 0 (the bias is a byte, so byte = bias decodes to exactly 0)
        for (int k = 0; k < 6; k++) {
            assertThat(ptm.scales[k]).as("scale %d", k).isBetween(1.0, MAX_SCALE);
            assertThat(ptm.biases[k]).as("bias %d", k).isBetween(0, 255);
        }
        DiffuseImages exact = new DiffuseImages(s.colour(), s.normals());
        for (Light l : LightDome.heldOut(RtiExport.HELD_OUT)) {
            double psnr = Psnr.of(exact.image(l), ptm.relight(l.x(), l.y()));
            assertThat(psnr).as("PSNR at %s", l).isGreaterThanOrEqualTo(MIN_PSNR);
        }
        // the figure the command prints is the one a reader gets
        assertThat(report.worstPsnr()).isGreaterThanOrEqualTo(MIN_PSNR);
    }

    @Test void relightPtmFolderRelightsTheSample() throws IOException {
        relightFolder(RtiBasis.PTM, "lrgb", 9);
    }

    @Test void relightHshFolderRelightsTheSample() throws IOException {
        relightFolder(RtiBasis.HSH, "rgb", 27);
    }

    private void relightFolder(RtiBasis basis, String colorspace, int nplanes) throws IOException {
        RtiSurfaces.Surface s = RtiSurfaces.sample();
        RtiExport.Report report = RtiExport.run(s.colour(), s.normals(), RtiExport.Format.RELIGHT, basis, 48, dir, "ignored");
        RelightReader r = new RelightReader(dir);
        assertThat(r.type).isEqualTo(basis.cliName());
        assertThat(r.colorspace).isEqualTo(colorspace);
        assertThat(r.nplanes).isEqualTo(nplanes);
        assertThat(r.number("quality")).isGreaterThanOrEqualTo(95);
        assertThat(r.lights).hasSize(3 * 48);
        if (colorspace.equals("lrgb")) {   // the colour plane is stored as it is
            assertThat(r.scale[0]).isEqualTo(1.0);
            assertThat(r.bias[0]).isEqualTo(0.0);
        }
        for (int j = 0; 3 * j < nplanes; j++) assertThat(JpegSampling.factors(dir.resolve("plane_" + j + ".jpg"))).containsOnly(0x11);
        DiffuseImages exact = new DiffuseImages(s.colour(), s.normals());
        for (Light l : LightDome.heldOut(RtiExport.HELD_OUT)) {
            double psnr = Psnr.of(exact.image(l), r.relight(l.x(), l.y()));
            assertThat(psnr).as("PSNR at %s", l).isGreaterThanOrEqualTo(MIN_PSNR);
        }
        assertThat(report.worstPsnr()).isGreaterThanOrEqualTo(MIN_PSNR);
        assertThat(report.files()).allMatch(Files::exists);
    }

    /** A light from the canvas top must brighten the dome's upper (top-facing) slopes everywhere: catches a flipped lv or row order. */
    @Test void lightFromTheTopBrightensTheTopOfADome() throws IOException {
        RtiSurfaces.Surface dome = RtiSurfaces.dome(64, 48, 20);
        Light top = Light.towards(0, 0.6, 0.8);
        RgbaImage render = new DiffuseImages(dome.colour(), dome.normals()).image(top);
        assertTopBrighter("render", render);
        assertTopBrighter("reference renderer", RtiExport.exact(dome.colour(), dome.normals(), top));

        Path ptmDir = dir.resolve("ptm");
        RtiExport.run(dome.colour(), dome.normals(), RtiExport.Format.PTM, RtiBasis.PTM, 24, ptmDir, "dome");
        assertTopBrighter("PTM", new PtmReader(ptmDir.resolve("dome.ptm")).relight(top.x(), top.y()));
        for (RtiBasis b : RtiBasis.values()) {
            Path d = dir.resolve(b.cliName());
            RtiExport.run(dome.colour(), dome.normals(), RtiExport.Format.RELIGHT, b, 24, d, "dome");
            assertTopBrighter("Relight " + b, new RelightReader(d).relight(top.x(), top.y()));
        }
    }

    /** Rows 10..17 cross the dome's upper slopes, rows 30..37 its lower ones (the dome spans rows 6..42). */
    private static void assertTopBrighter(String what, RgbaImage image) {
        double upper = mean(image, 24, 10, 40, 18), lower = mean(image, 24, 30, 40, 38);
        assertThat(upper).as("%s: upper slopes %.1f vs lower %.1f", what, upper, lower).isGreaterThan(lower + 20);
    }

    private static double mean(RgbaImage image, int x0, int y0, int x1, int y1) {
        double sum = 0;
        for (int y = y0; y < y1; y++)
            for (int x = x0; x < x1; x++) sum += image.argb(x, y) >> 8 & 0xff;
        return sum / ((x1 - x0) * (y1 - y0));
    }

    @Test void aFileWhereTheFolderShouldBeIsRefused() throws IOException {
        Path file = Files.writeString(dir.resolve("taken"), "x");
        RtiSurfaces.Surface s = RtiSurfaces.random(8, 8, 1);
        org.assertj.core.api.Assertions.assertThatThrownBy(() ->
                        RtiExport.run(s.colour(), s.normals(), RtiExport.Format.PTM, RtiBasis.PTM, 6, file, "x"))
                .isInstanceOf(org.treps.model.BadInputException.class).hasMessageContaining("folder");
        assertThat(Files.readString(file)).isEqualTo("x");
    }

    /** An HSH export writes 9 planes, a PTM one 3: over the larger one, the folder must hold the 3 and info.json only. */
    @Test void aRelightExportOverALargerEarlierOneLeavesNoStalePlanes() throws IOException {
        RtiSurfaces.Surface s = RtiSurfaces.random(16, 12, 3);
        Path out = dir.resolve("relight");
        RtiExport.run(s.colour(), s.normals(), RtiExport.Format.RELIGHT, RtiBasis.HSH, 12, out, "x");
        assertThat(Files.exists(out.resolve("plane_8.jpg"))).isTrue();
        RtiExport.Report second = RtiExport.run(s.colour(), s.normals(), RtiExport.Format.RELIGHT, RtiBasis.PTM, 12, out, "x");
        try (var files = Files.list(out)) {
            assertThat(files.map(f -> f.getFileName().toString())).containsExactlyInAnyOrder("info.json", "plane_0.jpg", "plane_1.jpg", "plane_2.jpg");
        }
        assertThat(new RelightReader(out).nplanes).isEqualTo(9);
        assertThat(second.files()).allMatch(Files::exists);
        try (var siblings = Files.list(dir)) {
            assertThat(siblings.map(f -> f.getFileName().toString())).containsExactly("relight");
        }
    }

    /** The swap replaces the whole folder; a PTM or a user's file beside the planes must come through it. */
    @Test void aRelightExportKeepsTheOtherFilesOfItsFolder() throws IOException {
        RtiSurfaces.Surface s = RtiSurfaces.random(8, 8, 2);
        Path out = dir.resolve("both");
        RtiExport.run(s.colour(), s.normals(), RtiExport.Format.PTM, RtiBasis.PTM, 6, out, "x");
        byte[] ptm = Files.readAllBytes(out.resolve("x.ptm"));
        Files.writeString(out.resolve("notes.txt"), "mine");
        RtiExport.run(s.colour(), s.normals(), RtiExport.Format.RELIGHT, RtiBasis.PTM, 6, out, "x");
        assertThat(Files.readAllBytes(out.resolve("x.ptm"))).isEqualTo(ptm);
        assertThat(Files.readString(out.resolve("notes.txt"))).isEqualTo("mine");
        assertThat(new RelightReader(out).nplanes).isEqualTo(9);
    }
}
