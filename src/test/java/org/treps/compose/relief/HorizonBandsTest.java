package org.treps.compose.relief;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.Random;
import org.junit.jupiter.api.Test;
import org.treps.model.HeightMap;

/** The horizons handed out a band at a time are the words the whole bake packs, whatever the band. */
class HorizonBandsTest {
    @Test void everyBandGivesTheBakesWords() {
        int w = 131, h = 97;
        Random rnd = new Random(7);
        float[] d = new float[w * h];
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++) d[y * w + x] = (float) (0.5 + 0.4 * Math.sin(x / 9.0) * Math.cos(y / 13.0) + 0.1 * rnd.nextDouble());
        HorizonMap whole = HorizonBaker.bake(new HeightMap(w, h, d), 12);
        for (int band : new int[] {1, 7, 64, 200}) {
            HorizonBands bands = new HorizonBands(w, h, 12, (y0, y1, out) -> System.arraycopy(d, y0 * w, out, 0, (y1 - y0) * w), band);
            int[] low = new int[band * w], high = new int[band * w];
            for (int y = 0; y < h; ) {
                int n = bands.nextRows();
                assertThat(bands.next(low, high)).isEqualTo(y);
                for (int i = 0; i < n * w; i++) {
                    assertThat(low[i]).as("band %d, texel %d", band, y * w + i).isEqualTo(whole.lowAzimuths()[y * w + i]);
                    assertThat(high[i]).as("band %d, texel %d", band, y * w + i).isEqualTo(whole.highAzimuths()[y * w + i]);
                }
                y += n;
            }
            assertThat(bands.nextRows()).isZero();
        }
    }
}
