package org.treps.io.maps;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.file.Path;
import java.util.Map;
import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.treps.io.ImageFiles;
import org.treps.io.PngEncoder;
import org.treps.model.BadInputException;
import org.treps.model.HeightMap;
import org.treps.model.NormalMap;
import org.treps.model.RgbaImage;
import org.treps.model.YAxis;

/** Maps decoded a band of rows at a time (held as samples, or read from the file as they go) are the maps read whole, and are checked as strictly. */
class MapRowsTest {
    @TempDir Path dir;

    static NormalMap tilted(int w, int h) {
        NormalMap n = NormalMap.flat(w, h);
        SplittableRandom r = new SplittableRandom(11);
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++) {
                double a = 0.6 * r.nextDouble(), b = 0.6 * r.nextDouble() - 0.3, len = Math.sqrt(a * a + b * b + 1);
                n.set(x, y, (float) (a / len), (float) (b / len), (float) (1 / len));
            }
        return n;
    }

    @Test void normalRowsAreTheNormalsReadWholeStreamedOrHeld() {
        int w = 53, h = 41;
        Path png = dir.resolve("n.png"), rgba = dir.resolve("n-rgba.png"), down = dir.resolve("n-dx.png");
        NormalMap n = tilted(w, h);
        NormalMapFiles.write(n, png, YAxis.UP);
        NormalMapFiles.write(n, down, YAxis.DOWN);
        ImageFiles.writePng(ImageFiles.read(png), rgba);   // the same samples as RGBA: no row reader, held
        for (Path f : new Path[] {png, down, rgba}) {
            float[] whole = NormalMapFiles.read(f, w, h, YAxis.UP).data();
            for (NormalMapRows rows : new NormalMapRows[] {NormalMapFiles.stream(f, w, h, YAxis.UP), NormalMapFiles.open(f, w, h, YAxis.UP)}) {
                float[] band = new float[3 * w * 5];
                for (int y = 0; y < h; y += 5) {
                    int y1 = Math.min(h, y + 5);
                    rows.decode(y, y1, band);
                    for (int i = 0; i < 3 * w * (y1 - y); i++) assertThat(band[i]).as("%s %d", f.getFileName(), 3 * w * y + i).isEqualTo(whole[3 * w * y + i]);
                }
            }
        }
    }

    @Test void aStreamedNormalMapIsCheckedAsOneReadWhole() {
        int w = 32, h = 32;
        byte[] rgb = new byte[3 * w * h];
        SplittableRandom r = new SplittableRandom(3);
        for (int i = 0; i < rgb.length; i++) rgb[i] = (byte) r.nextInt(256);
        Path f = dir.resolve("noise.png");
        ImageFiles.writePng(new PngEncoder.Pixels(w, h, 3, 1, rgb), Map.of(), f);
        assertThatThrownBy(() -> NormalMapFiles.stream(f, w, h, YAxis.UP)).isInstanceOf(BadInputException.class)
                .hasMessageStartingWith(f + ": not a normal map").hasMessageContaining("unit-length check failed");
        assertThatThrownBy(() -> NormalMapFiles.stream(f, w, h + 1, YAxis.UP)).hasMessage(f + ": normal map is 32x32 but the painting is 32x33");
    }

    @Test void heightRowsAreTheHeightsReadWhole() {
        int w = 37, h = 29;
        float[] hs = new float[w * h];
        SplittableRandom r = new SplittableRandom(2);
        for (int i = 0; i < hs.length; i++) hs[i] = (float) r.nextDouble();
        int[] grey = new int[w * h];
        for (int i = 0; i < grey.length; i++) grey[i] = 0xFF000000 | r.nextInt(0x1000000);
        Path sixteen = dir.resolve("h16.png"), eight = dir.resolve("h8.png"), colour = dir.resolve("hc.png");
        HeightMapFiles.write(new HeightMap(w, h, hs), sixteen, 16);
        HeightMapFiles.write(new HeightMap(w, h, hs), eight, 8);
        ImageFiles.writePng(new RgbaImage(w, h, grey), colour);
        for (Path f : new Path[] {sixteen, eight, colour}) {
            float[] whole = HeightMapFiles.read(f, w, h).data(), band = new float[w * 4];
            HeightMapFiles.Rows rows = HeightMapFiles.open(f, w, h);
            for (int y = 0; y < h; y += 4) {
                int y1 = Math.min(h, y + 4);
                rows.decode(y, y1, band);
                for (int i = 0; i < w * (y1 - y); i++) assertThat(band[i]).isEqualTo(whole[w * y + i]);
            }
        }
    }
}
