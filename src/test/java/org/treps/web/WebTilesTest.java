package org.treps.web;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.image.BufferedImage;
import java.awt.image.DataBufferByte;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.treps.io.ImageFiles;
import org.treps.io.Json;
import org.treps.io.maps.HeightMapFiles;
import org.treps.io.maps.NormalMapFiles;
import org.treps.model.HeightMap;
import org.treps.model.NormalMap;
import org.treps.model.RgbaImage;
import org.treps.model.YAxis;
import org.treps.render.Lighting;
import org.treps.render.Relief;
import org.treps.render.ReliefMaps;
import org.treps.render.Shading;

/**
 * A large canvas's tiles, written a band of rows at a time (WebTiles, from maps held whole or from their files), are
 * byte for byte those of the export that held every level whole, which this test keeps as its reference: the same
 * steps, level after level shrunk whole, each tile cropped from its level's samples. Odd sizes, so the box filter meets
 * partial blocks at the edges, and tiles with and without margins.
 */
class WebTilesTest {
    /** 2 x 1 full-resolution tiles of odd widths, levels 1, 2, 4 and the overview at 8; the level's horizons shrunk by 2, then 1. */
    static final int W = 2301, H = 1101;
    static final double DEPTH = 6;

    @TempDir Path dir;

    @Test void theTilesFromTheRowsAreThoseOfTheWholeLevels() throws Exception {
        Path colour = dir.resolve("colour.png"), normal = dir.resolve("normal.png"), height = dir.resolve("height.png");
        writeMaps(W, H, colour, normal, height, true);
        // the maps as render and the GUI hold them, whole
        RgbaImage c = ImageFiles.read(colour);
        NormalMap n = NormalMapFiles.read(normal, W, H, YAxis.UP);
        HeightMap hm = HeightMapFiles.read(height, W, H);
        WebScene scene = new WebScene("t", c, n, ReliefMaps.bake(hm, DEPTH), Shading.BLINN_PHONG, Lighting.defaults(), Relief.DEFAULT);
        assertThat(WebMaps.horizonFactor(W, H)).isEqualTo(2);

        Path whole = dir.resolve("whole"), files = dir.resolve("files");
        WebExport.Report r = WebExport.write(whole, scene);
        assertThat(r.tiles()).isEqualTo(2);
        List<String> expected = referenceTiles(scene);
        List<WebPyramid.Tile> tiles = allTiles(W, H);
        assertThat(tiles).hasSize(expected.size());
        for (int i = 0; i < tiles.size(); i++)
            assertThat(Files.readString(whole.resolve(tiles.get(i).script()))).as(tiles.get(i).id()).isEqualTo(expected.get(i));
        assertThat(Files.readString(whole.resolve("preview.js"))).isEqualTo(referencePreview(scene));

        WebExport.write(files, new WebFileScene("t", WebMapFiles.open(colour, normal, height, DEPTH), Shading.BLINN_PHONG, Lighting.defaults(),
                Relief.DEFAULT, false), colour, normal, height);
        assertSameFolders(whole, files);
    }

    @Test void aStripWithoutReliefToo() throws Exception {
        int w = 4200, h = 37;   // three tiles in a row, no margin above or below, the normals alone
        Path colour = dir.resolve("colour.png"), normal = dir.resolve("normal.png");
        writeMaps(w, h, colour, normal, null, false);
        WebScene scene = new WebScene("s", ImageFiles.read(colour), NormalMapFiles.read(normal, w, h, YAxis.UP), null, Shading.PHONG,
                Lighting.defaults(), Relief.NONE);
        Path whole = dir.resolve("whole"), files = dir.resolve("files");
        WebExport.write(whole, scene);
        List<String> expected = referenceTiles(scene);
        List<WebPyramid.Tile> tiles = allTiles(w, h);
        for (int i = 0; i < tiles.size(); i++) assertThat(Files.readString(whole.resolve(tiles.get(i).script()))).isEqualTo(expected.get(i));
        assertThat(Files.readString(whole.resolve("preview.js"))).isEqualTo(referencePreview(scene));
        WebExport.write(files, new WebFileScene("s", WebMapFiles.open(colour, normal, null, DEPTH), Shading.PHONG, Lighting.defaults(), Relief.NONE, false));
        assertSameFolders(whole, files);
    }

    /** The tile scripts as the export wrote them before it went by rows: every level whole, shrunk from the one before. */
    static List<String> referenceTiles(WebScene scene) {
        List<String> out = new ArrayList<>();
        WebScene level = scene;
        int at = 1;
        for (WebPyramid.Level l : WebPyramid.levels(scene.colour().width(), scene.colour().height())) {
            if (l.factor() > at) level = level.shrunk(l.factor() / at);
            at = l.factor();
            WebMaps.Level samples = WebMaps.Level.of(level, false);
            for (WebPyramid.Tile t : l.tiles())
                out.add("// one tile of the painting's level of detail " + l.factor() + " (maps.js lists them)\ntrepsTile("
                        + Json.writeCompact(t.id()).trim() + ", " + Json.writeCompact(samples.maps(t.x0(), t.y0(), t.x1(), t.y1())).trim() + ");\n");
        }
        return out;
    }

    static String referencePreview(WebScene scene) {
        int w = scene.colour().width(), h = scene.colour().height();
        // the coarsest level shrunk once more, each level from the one before (not the whole at once: the roundings differ)
        WebScene o = scene;
        for (int f = 2; f <= WebPyramid.overviewFactor(w, h); f *= 2) o = o.shrunk(2);
        Object overview = Json.object("width", o.colour().width(), "height", o.colour().height(), "maps", WebMaps.overview(o));
        return "// the overview of a large canvas, drawn while the tiles its view needs load (null: the canvas is small enough without)\n"
                + "window.TREPS_PREVIEW = " + Json.write(overview).trim() + ";\n";
    }

    static List<WebPyramid.Tile> allTiles(int w, int h) {
        List<WebPyramid.Tile> tiles = new ArrayList<>();
        for (WebPyramid.Level l : WebPyramid.levels(w, h)) tiles.addAll(l.tiles());
        return tiles;
    }

    static void assertSameFolders(Path a, Path b) throws Exception {
        List<Path> left = files(a), right = files(b);
        assertThat(right.stream().map(p -> b.relativize(p).toString()).toList()).isEqualTo(left.stream().map(p -> a.relativize(p).toString()).toList());
        for (Path p : left) assertThat(Files.readAllBytes(b.resolve(a.relativize(p).toString()))).as(a.relativize(p).toString()).isEqualTo(Files.readAllBytes(p));
    }

    private static List<Path> files(Path root) throws Exception {
        try (Stream<Path> s = Files.walk(root)) {
            return s.filter(Files::isRegularFile).sorted().toList();
        }
    }

    /**
     * Seeded maps: brush-like ridges with noise as 16-bit heights, normals from them as an 8-bit PNG, and a noisy
     * colour written by ImageIO (whose rows take every PNG filter, which io.PngRgbRows undoes as it reads).
     */
    static void writeMaps(int w, int h, Path colour, Path normal, Path height, boolean relief) throws Exception {
        Random rnd = new Random(23);
        float[] hs = new float[w * h];
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++)
                hs[y * w + x] = (float) Math.max(0, Math.min(1, 0.5 + 0.3 * Math.sin(2 * Math.PI * (x + 0.4 * y) / 61.0) * Math.sin(2 * Math.PI * y / 173.0)
                        + 0.15 * Math.sin(2 * Math.PI * (x - y) / 389.0) + 0.02 * rnd.nextGaussian()));
        NormalMap n = NormalMap.flat(w, h);
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++) {
                double gx = (hs[y * w + Math.min(w - 1, x + 1)] - hs[y * w + Math.max(0, x - 1)]) * DEPTH / 2;
                double gy = (hs[Math.min(h - 1, y + 1) * w + x] - hs[Math.max(0, y - 1) * w + x]) * DEPTH / 2;
                double len = Math.sqrt(gx * gx + gy * gy + 1);
                n.set(x, y, (float) (-gx / len), (float) (gy / len), (float) (1 / len));
            }
        NormalMapFiles.write(n, normal, YAxis.UP);
        if (relief) HeightMapFiles.write(new HeightMap(w, h, hs), height, 16);
        BufferedImage img = new BufferedImage(w, h, BufferedImage.TYPE_3BYTE_BGR);
        byte[] bgr = ((DataBufferByte) img.getRaster().getDataBuffer()).getData();
        for (int i = 0; i < w * h; i++) {
            int x = i % w, y = i / w;
            bgr[3 * i] = (byte) (110 + 60 * Math.sin((x + y) / 41.0) + rnd.nextInt(20));
            bgr[3 * i + 1] = (byte) (120 + 80 * Math.cos(y / 25.0) + rnd.nextInt(20));
            bgr[3 * i + 2] = (byte) (130 + 90 * Math.sin(x / 30.0) + rnd.nextInt(20));
        }
        ImageFiles.writePng(img, colour);
        assertThat(new String(Files.readAllBytes(colour), 25, 1, StandardCharsets.ISO_8859_1).charAt(0)).as("an RGB PNG (colour type 2)").isEqualTo((char) 2);
    }
}
