package org.treps.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@code treps capture} as a user calls it, on the Blender Cycles photos of src/test/resources/capture. */
class CaptureCommandTest {
    static final Path TRUTH = Path.of("src/test/resources/capture/diffuse");
    @TempDir Path dir;

    /** The 24 photos and their LP file, copied so a test may spoil them. */
    Path copyOfTruth() throws Exception {
        Path set = dir.resolve("set");
        Files.createDirectories(set);
        try (Stream<Path> s = Files.list(TRUTH)) {
            for (Path p : s.toList()) Files.copy(p, set.resolve(p.getFileName()));
        }
        return set.resolve("lights.lp");
    }

    static List<String> lpLines(Path lp) throws Exception { return new ArrayList<>(Files.readAllLines(lp)); }

    @Test void writes_a_folder_that_info_and_mesh_open_as_a_painting() throws Exception {
        Path out = dir.resolve("out");
        Cli r = Cli.run("capture", TRUTH.resolve("lights.lp").toString(), "--out-dir", out.toString(), "--pixel-mm", "0.25",
                "--sphere", "207.4,48.6,38.4");
        assertThat(r.code()).as(r.toString()).isEqualTo(Main.OK);
        for (String f : List.of("lights_normal_gl.png", "lights_height.png", "lights_albedo.png", "lights_confidence.png", "lights.lp", "capture.json"))
            assertThat(out.resolve(f)).exists();
        assertThat(r.out()).contains("24 photos of 256x256").contains("mm");
        Cli info = Cli.run("info", out.toString());
        assertThat(info.code()).as(info.toString()).isEqualTo(Main.OK);
        assertThat(info.out()).contains("measured:").containsPattern("depth: +\\d+\\.\\d{3} mm");
        // the relief of the Cycles scene is 0.103 units deep at 128 pixels a unit: 13.2 pixels, 3.3 mm at 0.25 mm a pixel
        double mm = Double.parseDouble(info.out().replaceAll("(?s).*depth: +([0-9.]+) mm.*", "$1"));
        assertThat(mm).isBetween(3.3 * 0.85, 3.3 * 1.15);
        Cli mesh = Cli.run("mesh", out.toString(), "--out", dir.resolve("c.stl").toString());
        assertThat(mesh.code()).as(mesh.toString()).isEqualTo(Main.OK);
        assertThat(mesh.out()).as("the measured width and depth").contains(String.format(java.util.Locale.ROOT, "size: 64.0 x 64.0 x %.2f mm", 2 + mm));
    }

    @Test void build_rti_and_web_open_a_capture_and_use_its_measured_maps() throws Exception {
        Path out = dir.resolve("cap");
        assertThat(Cli.run("capture", TRUTH.resolve("lights.lp").toString(), "--out-dir", out.toString()).code()).isZero();
        Path n = dir.resolve("built_normal.png"), h = dir.resolve("built_height.png");
        Cli b = Cli.run("build", out.toString(), "--bits", "16", "--normal", n.toString(), "--height", h.toString());
        assertThat(b.code()).as(b.toString()).isZero();
        // the chain does not run on a measured surface: the maps come back, to the one step the normal map's
        // read (which renormalises each vector) and write may round
        for (String[] pair : new String[][] {{"built_normal.png", "cap/lights_normal_gl.png"}, {"built_height.png", "cap/lights_height.png"}}) {
            java.awt.image.Raster got = ImageIO.read(dir.resolve(pair[0]).toFile()).getRaster(), want = ImageIO.read(dir.resolve(pair[1]).toFile()).getRaster();
            int[] a = got.getPixels(0, 0, got.getWidth(), got.getHeight(), (int[]) null), e = want.getPixels(0, 0, want.getWidth(), want.getHeight(), (int[]) null);
            int worst = 0;
            for (int i = 0; i < a.length; i++) worst = Math.max(worst, Math.abs(a[i] - e[i]));
            assertThat(worst).as(pair[0] + ": largest difference in 16-bit steps").isLessThanOrEqualTo(1);
        }
        // a folder of captures builds as a batch of them
        Path batch = dir.resolve("batch-out");
        Cli all = Cli.run("build", dir.toString(), "--out-dir", batch.toString());
        assertThat(all.code()).as(all.toString()).isZero();
        assertThat(batch.resolve("lights_height.png")).exists();
        Cli rti = Cli.run("rti", out.toString(), "--out", dir.resolve("rti").toString(), "--lights", "8");
        assertThat(rti.code()).as(rti.toString()).isZero();
        Cli web = Cli.run("web", out.toString(), "--out", dir.resolve("web").toString());
        assertThat(web.code()).as(web.toString()).isZero();
        assertThat(dir.resolve("web").resolve("index.html")).exists();
    }

    @Test void each_output_on_its_own_in_8_bits() throws Exception {
        Path n = dir.resolve("n.png"), c = dir.resolve("c.png");
        Cli r = Cli.run("capture", TRUTH.resolve("lights.lp").toString(), "--normal", n.toString(), "--confidence", c.toString(), "--bits", "8");
        assertThat(r.code()).as(r.toString()).isEqualTo(Main.OK);
        BufferedImage img = ImageIO.read(n.toFile());
        assertThat(img.getColorModel().getComponentSize(0)).isEqualTo(8);
        assertThat(ImageIO.read(c.toFile()).getWidth()).isEqualTo(256);
        try (Stream<Path> s = Files.list(dir)) {
            assertThat(s.map(p -> p.getFileName().toString()).sorted().toList()).containsExactly("c.png", "n.png");
        }
    }

    /** Exit 3, one line naming the file and the fault, and nothing written. */
    void refused(Path lp, String expected, String... more) throws Exception {
        Path out = dir.resolve("refused-out");
        List<String> args = new ArrayList<>(List.of("capture", lp.toString(), "--out-dir", out.toString()));
        args.addAll(List.of(more));
        Cli r = Cli.run(args.toArray(new String[0]));
        assertThat(r.code()).as(r.toString()).isEqualTo(Main.BAD_INPUT);
        assertThat(r.errLines()).hasSize(1);
        assertThat(r.err()).contains(expected).doesNotContain("Exception");
        assertThat(out).doesNotExist();
    }

    /** The truth's LP file with line {@code index} edited is refused with {@code expected}. */
    private void refusedWithLine(int index, java.util.function.UnaryOperator<String> edit, String expected) throws Exception {
        Path lp = copyOfTruth();
        List<String> l = lpLines(lp);
        l.set(index, edit.apply(l.get(index)));
        Files.write(lp, l);
        refused(lp, expected);
    }

    @Test void a_count_that_disagrees_with_the_lines() throws Exception {
        refusedWithLine(0, line -> "25", "lights.lp:1: says 25 photos but 24 lines follow");
    }

    @Test void a_missing_photo() throws Exception {
        refusedWithLine(3, line -> line.replace("02.png", "gone.png"), "lights.lp:4: photo gone.png not found");
    }

    @Test void a_light_of_zero_length() throws Exception {
        refusedWithLine(5, line -> "04.png 0 0 0", "lights.lp:6: the light direction 0 0 0 has no length");
    }

    @Test void photos_of_different_sizes() throws Exception {
        Path lp = copyOfTruth();
        ImageIO.write(new BufferedImage(100, 80, BufferedImage.TYPE_INT_RGB), "png", lp.resolveSibling("07.png").toFile());
        refused(lp, "07.png: photo is 100x80 but 00.png is 256x256");
    }

    @Test void fewer_than_three_photos() throws Exception {
        Path lp = copyOfTruth();
        List<String> l = lpLines(lp);
        Files.write(lp, List.of("2", l.get(1), l.get(2)));
        refused(lp, "needs at least 3 photos");
    }

    @Test void lights_in_one_plane() throws Exception {
        Path lp = copyOfTruth();
        List<String> l = new ArrayList<>(List.of("4"));
        for (int k = 0; k < 4; k++) {
            double a = Math.toRadians(20 + 40 * k);
            l.add(String.format(java.util.Locale.ROOT, "%02d.png %.4f 0 %.4f", k, Math.cos(a), Math.sin(a)));
        }
        Files.write(lp, l);
        refused(lp, "lie in one plane");
    }

    @Test void a_photo_saturated_everywhere() throws Exception {
        Path lp = copyOfTruth();
        BufferedImage white = new BufferedImage(256, 256, BufferedImage.TYPE_INT_RGB);
        for (int y = 0; y < 256; y++) for (int x = 0; x < 256; x++) white.setRGB(x, y, 0xFFFFFF);
        ImageIO.write(white, "png", lp.resolveSibling("11.png").toFile());
        refused(lp, "11.png: is saturated everywhere");
    }

    @Test void no_sphere_where_auto_was_asked() throws Exception {
        Path folder = dir.resolve("grey");
        Files.createDirectories(folder);
        for (int k = 0; k < 4; k++) {
            BufferedImage g = new BufferedImage(64, 64, BufferedImage.TYPE_INT_RGB);
            for (int y = 0; y < 64; y++) for (int x = 0; x < 64; x++) g.setRGB(x, y, 0x808080 + k);
            ImageIO.write(g, "png", folder.resolve(k + ".png").toFile());
        }
        refused(folder, "no glossy sphere found", "--sphere", "auto");
    }

    @Test void a_folder_without_sphere_mode() throws Exception {
        refused(TRUTH, "give --sphere auto");
    }

    @Test void an_output_onto_a_photo() throws Exception {
        Path lp = copyOfTruth();
        Cli r = Cli.run("capture", lp.toString(), "--normal", lp.resolveSibling("03.png").toString());
        assertThat(r.code()).as(r.toString()).isEqualTo(Main.BAD_INPUT);
        assertThat(r.err()).contains("refusing to overwrite an input");
        assertThat(Files.size(lp.resolveSibling("03.png"))).isEqualTo(Files.size(TRUTH.resolve("03.png")));
    }

    @Test void no_output_asked_for_is_a_usage_error_line() throws Exception {
        Cli r = Cli.run("capture", TRUTH.resolve("lights.lp").toString());
        assertThat(r.code()).isEqualTo(Main.BAD_INPUT);
        assertThat(r.err()).contains("give at least one of --normal");
    }
}
