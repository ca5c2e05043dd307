package org.treps.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import org.junit.jupiter.api.Test;
import org.treps.io.PaintingFiles;
import org.treps.mesh.GreedyTriangulator;
import org.treps.model.HeightMap;
import org.treps.model.Progress;
import org.treps.rti.LightDome;
import org.treps.rti.RtiBasis;
import org.treps.rti.RtiFit;

/** The work that was silent reports to the commands' bars: the stroke check pass, the mesh's tiles, the RTI fit's rows. */
class LongWorkProgressTest {
    /** Every update, from whichever thread. */
    private static final class Heard implements Progress {
        final List<long[]> updates = new CopyOnWriteArrayList<>();

        @Override public void update(long done, long total) { updates.add(new long[] {done, total}); }

        long mostDone() { return updates.stream().mapToLong(u -> u[0]).max().orElse(-1); }

        long total() { return updates.get(updates.size() - 1)[1]; }
    }

    @Test void the_check_pass_reports_the_stroke_file_up_to_its_size() throws Exception {
        Path sample = Path.of("samples", "astronaut-strokes");
        Heard heard = new Heard();
        PaintingFiles.openToBuild(sample, heard);
        assertThat(heard.updates).isNotEmpty();
        assertThat(heard.total()).isEqualTo(Files.size(sample.resolve("painting.xml")));
        assertThat(heard.mostDone()).isEqualTo(heard.total());
    }

    @Test void the_tiled_mesh_reports_every_tile_once() {
        int w = 600, h = 520;   // maps from 512 px on are cut into 64 px tiles
        float[] z = new float[w * h];
        for (int i = 0; i < z.length; i++) z[i] = (float) (0.5 + 0.5 * Math.sin(i % w * 0.05) * Math.cos(i / w * 0.07));
        Heard heard = new Heard();
        GreedyTriangulator.triangulate(new HeightMap(w, h, z), 0.01, Integer.MAX_VALUE, heard);
        assertThat(heard.total()).isGreaterThan(1);
        assertThat(heard.updates).hasSize((int) heard.total());
        assertThat(heard.mostDone()).isEqualTo(heard.total());
    }

    @Test void the_rti_fit_reports_every_row_once() {
        int w = 7, h = 5;
        Heard heard = new Heard();
        RtiFit.fit(RtiBasis.PTM, RtiFit.Colour.LRGB, LightDome.lights(12), new RtiFit.Rows() {
            @Override public int width() { return w; }
            @Override public int height() { return h; }
            @Override public void row(int light, int y, int[] out) { java.util.Arrays.fill(out, 0xff806040 + light); }
        }, heard);
        assertThat(heard.updates).hasSize(h);
        assertThat(heard.total()).isEqualTo(h);
        assertThat(heard.mostDone()).isEqualTo(h);
    }
}
