package org.treps.io.mesh;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.offset;

import java.awt.Transparency;
import java.awt.color.ColorSpace;
import java.awt.image.BufferedImage;
import java.awt.image.ComponentColorModel;
import java.awt.image.DataBuffer;
import java.awt.image.Raster;
import java.awt.image.WritableRaster;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.treps.cli.Cli;
import org.treps.mesh.SurfaceChecks;
import org.treps.model.HeightMap;

/**
 * {@code treps mesh} end to end: each format read back by the readers in {@link TriangleSoup}, closed,
 * outward, of the size asked for, and within E * D of the 16-bit height export at every pixel centre.
 */
class MeshExportTest {
    /** Past TiledTriangulation's CUT_FROM on both axes, so the default run is cut into tiles (11 x 8, merged into cells where smooth) and the seams are checked too. */
    static final int W = 720, H = 540;
    static final double WIDTH = 120, DEPTH = 3, BASE = 1.5, ERROR = 0.01;
    @TempDir Path dir;
    Path dome;

    /** A 16-bit gray PNG of a smooth dome on a gentle slope: a plain-image painting whose height is its gray. */
    static Path domePng(Path dir) throws IOException {
        ComponentColorModel cm = new ComponentColorModel(ColorSpace.getInstance(ColorSpace.CS_GRAY), new int[] {16}, false, false,
                Transparency.OPAQUE, DataBuffer.TYPE_USHORT);
        WritableRaster r = cm.createCompatibleWritableRaster(W, H);
        for (int y = 0; y < H; y++)
            for (int x = 0; x < W; x++) {
                double dx = (x + 0.5 - 50 * W / 120.0) / (40 * W / 120.0), dy = (y + 0.5 - 40 * W / 120.0) / (35 * W / 120.0), d2 = dx * dx + dy * dy;
                double h = 0.1 + 0.2 * x / W + (d2 < 1 ? 0.6 * Math.sqrt(1 - d2) : 0);
                r.setSample(x, y, 0, (int) Math.round(h * 65535));
            }
        Path f = dir.resolve("dome.png");
        ImageIO.write(new BufferedImage(cm, r, false, null), "png", f.toFile());
        return f;
    }

    @BeforeEach void painting() throws IOException {
        dome = domePng(dir);
    }

    private Cli mesh(Path out, String... more) {
        String[] base = {"mesh", dome.toString(), "--out", out.toString(), "--error", Double.toString(ERROR), "--width-mm", Double.toString(WIDTH),
                "--depth-mm", Double.toString(DEPTH), "--base-mm", Double.toString(BASE)};
        String[] args = java.util.Arrays.copyOf(base, base.length + more.length);
        System.arraycopy(more, 0, args, base.length, more.length);
        return Cli.run(args);
    }

    static TriangleSoup read(Path f) throws IOException {
        String n = f.getFileName().toString();
        return n.endsWith(".stl") ? TriangleSoup.stl(f) : n.endsWith(".obj") ? TriangleSoup.obj(f) : TriangleSoup.glb(f);
    }

    @ParameterizedTest
    @ValueSource(strings = {"stl", "obj", "glb"})
    void each_format_is_a_closed_solid_within_the_error_bound(String format) throws IOException {
        Path out = dir.resolve("dome." + format);
        Cli r = mesh(out);
        assertThat(r.code()).as(r.toString()).isZero();
        TriangleSoup s = read(out);
        assertThat(MeshChecks.closedProblem(s)).isNull();
        assertThat(MeshChecks.volume(s)).isGreaterThan(WIDTH * WIDTH * H / W * BASE);

        Path heights = dir.resolve("h16.png");
        assertThat(Cli.run("build", dome.toString(), "--bits", "16", "--height", heights.toString(), "--normal", dir.resolve("n.png").toString()).code()).isZero();
        Raster h16 = ImageIO.read(heights.toFile()).getRaster();
        HeightMap expected = new HeightMap(W, H);
        double hi = 0;
        for (int y = 0; y < H; y++)
            for (int x = 0; x < W; x++) {
                expected.set(x, y, h16.getSample(x, y, 0) / 65535f);
                hi = Math.max(hi, expected.get(x, y));
            }
        double[] b = MeshChecks.bounds(s);
        assertThat(b[0]).isEqualTo(0);
        assertThat(b[1]).isEqualTo(0);
        assertThat(b[2]).isEqualTo(0);
        assertThat(b[3]).isCloseTo(WIDTH, offset(1e-4));
        assertThat(b[4]).isCloseTo(WIDTH * H / W, offset(1e-4));
        // the top vertex is some node, at most the highest pixel and within E * D of it
        assertThat(b[5]).isBetween(BASE + (hi - ERROR) * DEPTH - 1e-4, BASE + hi * DEPTH + DEPTH / 65535 + 1e-5);

        double[][] top = MeshChecks.top(s, W / WIDTH);
        double[] z = top[2];
        for (int i = 0; i < z.length; i++) z[i] = (z[i] - BASE) / DEPTH;
        int[] tri = new int[z.length];
        for (int i = 0; i < tri.length; i++) tri[i] = i;
        double worst = SurfaceChecks.maxErrorAtPixelCentres(expected, top[0], top[1], z, tri);
        // in height units: E, plus one 16-bit step of the export, plus the float32 rounding of z in mm
        assertThat(worst).as("largest error at the pixel centres").isNotNaN().isLessThanOrEqualTo(ERROR + 1 / 65535.0 + 1e-5);
        assertThat(s.triangles()).isLessThan(2 * W * H / 4);
        if (s.uvs() != null) {
            for (float u : s.uvs()) assertThat(u).isBetween(0f, 1f);
        }
    }

    @Test void obj_writes_its_material_and_textures_beside_it() throws IOException {
        Path out = dir.resolve("canvas.obj");
        assertThat(mesh(out).code()).isZero();
        String mtl = Files.readString(dir.resolve("canvas.mtl"));
        assertThat(mtl).contains("map_Kd canvas_colour.png").contains("norm canvas_normal.png").contains("map_Bump canvas_normal.png");
        assertThat(Files.readString(out)).startsWith("# TRePS").contains("mtllib canvas.mtl").contains("usemtl canvas");
        assertThat(ImageIO.read(dir.resolve("canvas_colour.png").toFile()).getWidth()).isEqualTo(W);
        assertThat(ImageIO.read(dir.resolve("canvas_normal.png").toFile()).getHeight()).isEqualTo(H);
    }

    @Test void without_a_base_the_obj_is_the_top_surface_alone() throws IOException {
        Path out = dir.resolve("open.obj");
        assertThat(Cli.run("mesh", dome.toString(), "--out", out.toString(), "--base-mm", "0").code()).isZero();
        TriangleSoup s = read(out);
        assertThat(MeshChecks.closedProblem(s)).contains("one triangle");
        assertThat(MeshChecks.bounds(s)[2]).isGreaterThan(0);
    }

    @Test void a_flat_image_is_a_handful_of_triangles() throws IOException {
        Path flat = dir.resolve("flat.png");
        ImageIO.write(new BufferedImage(300, 200, BufferedImage.TYPE_INT_RGB), "png", flat.toFile());
        Path out = dir.resolve("flat.stl");
        assertThat(Cli.run("mesh", flat.toString(), "--out", out.toString()).code()).isZero();
        TriangleSoup s = TriangleSoup.stl(out);
        assertThat(s.triangles()).isEqualTo(2 + 4 * 2 + 4);
        assertThat(MeshChecks.closedProblem(s)).isNull();
        assertThat(MeshChecks.volume(s)).isCloseTo(200 * (200 * 200 / 300.0) * 2, offset(1e-2));
    }

    @Test void the_triangle_cap_holds() throws IOException {
        Path out = dir.resolve("capped.stl");
        Cli r = Cli.run("mesh", dome.toString(), "--out", out.toString(), "--error", "0", "--max-triangles", "300");
        assertThat(r.code()).as(r.toString()).isZero();
        assertThat(r.out()).contains("mesh: 300 top triangles").containsPattern("mesh: (299|300) top");
    }

    @Test void stl_without_a_base_is_a_usage_error_naming_the_option() {
        Cli r = Cli.run("mesh", dome.toString(), "--out", dir.resolve("x.stl").toString(), "--base-mm", "0");
        assertThat(r.code()).isEqualTo(2);
        assertThat(r.err()).contains("--base-mm");
        assertThat(dir.resolve("x.stl")).doesNotExist();
    }

    @Test void obj_files_that_would_replace_an_input_are_refused() throws IOException {
        Path painting = dir.resolve("canvas_colour.png");
        Files.copy(dome, painting);
        byte[] before = Files.readAllBytes(painting);
        Cli r = Cli.run("mesh", painting.toString(), "--out", dir.resolve("canvas.obj").toString());
        assertThat(r.code()).isEqualTo(3);
        assertThat(r.errLines()).hasSize(1);
        assertThat(r.err()).contains("refusing to overwrite an input").contains("canvas_colour.png");
        assertThat(Files.readAllBytes(painting)).isEqualTo(before);
        assertThat(dir.resolve("canvas.obj")).doesNotExist();
        assertThat(dir.resolve("canvas.mtl")).doesNotExist();
    }

    @Test void an_unknown_extension_is_refused() {
        Cli r = Cli.run("mesh", dome.toString(), "--out", dir.resolve("x.ply").toString());
        assertThat(r.code()).isEqualTo(3);
        assertThat(r.err()).contains("x.ply").contains(".stl, .obj or .glb");
    }
}
