package org.treps.filters;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.treps.model.HeightMap;

class EmbossTest extends FilterContract {
    @Override List<Filter> filters() {
        return List.of(new Emboss(), new Emboss(0, 90, 20), new Emboss(270, 10, 1));
    }

    @Test
    void flat_field_is_lit_by_sin_elevation() {
        HeightMap out = new Emboss(135, 30, 4).apply(TestFields.constant(6, 6, 0.5f));
        for (float v : out.data()) assertThat(v).isCloseTo(0.5f, within(1e-6f));
    }

    @Test
    void slope_matches_the_lit_plane_formula() {
        int w = 12, h = 8;
        double s = 0.03, depth = 5, az = Math.toRadians(180), el = Math.toRadians(40);
        HeightMap in = new HeightMap(w, h);
        for (int y = 0; y < h; y++) for (int x = 0; x < w; x++) in.set(x, y, (float) (s * x));
        HeightMap out = new Emboss(180, 40, depth).apply(in);
        double nx = -depth * s, norm = Math.sqrt(nx * nx + 1);
        double expected = (nx * Math.cos(el) * Math.cos(az) + Math.sin(el)) / norm;
        for (int y = 1; y < h - 1; y++)
            for (int x = 1; x < w - 1; x++) assertThat((double) out.get(x, y)).isCloseTo(expected, within(1e-5));
    }
}
