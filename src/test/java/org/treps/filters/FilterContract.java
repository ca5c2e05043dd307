package org.treps.filters;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.treps.model.HeightMap;
import org.treps.model.NormalMap;

/**
 * What every filter promises, inherited by each filter's test: the input is not modified, the size is
 * kept, the result is deterministic and finite, and 1x1 and odd sizes work.
 */
abstract class FilterContract {
    /** The filters to check: a default and some non-default parameter sets. */
    abstract List<Filter> filters();

    @ParameterizedTest(name = "{0}x{1}")
    @CsvSource({"1,1", "7,5", "1,9", "9,1", "32,17"})
    void stroke_filters_keep_size_and_input_and_are_deterministic(int w, int h) {
        for (Filter f : filters()) {
            if (!(f instanceof StrokeFilter sf) || !f.type().stroke()) continue;
            StrokeField in = TestFields.randomStroke(w, h, 11 + w * 31L + h);
            float[] value = in.value().clone(), gray = in.gray().clone(), cov = in.coverage().clone();
            int[] colour = in.colour().pixels().clone();
            StrokeField out = sf.apply(in);
            assertThat(in.value()).as(f + " value").containsExactly(value);
            assertThat(in.gray()).as(f + " gray").containsExactly(gray);
            assertThat(in.coverage()).as(f + " coverage").containsExactly(cov);
            assertThat(in.colour().pixels()).as(f + " colour").containsExactly(colour);
            assertThat(out.width()).isEqualTo(w);
            assertThat(out.height()).isEqualTo(h);
            assertThat(out.value()).as(f + " value length").hasSize(w * h);
            assertThat(sf.apply(in).value()).as(f + " deterministic").containsExactly(out.value());
            for (float v : out.value()) assertThat(v).as(f + " value range").isBetween(0f, 1f);
        }
    }

    @ParameterizedTest(name = "{0}x{1}")
    @CsvSource({"1,1", "7,5", "1,9", "9,1", "32,17"})
    void texture_filters_keep_size_and_input_and_are_deterministic(int w, int h) {
        for (Filter f : filters()) {
            if (!(f instanceof TextureFilter tf) || !f.type().texture()) continue;
            HeightMap in = TestFields.randomHeight(w, h, 5 + w * 17L + h);
            HeightMap before = in.copy();
            HeightMap out = tf.apply(in);
            assertThat(in).as(f + " input").isEqualTo(before);
            assertThat(out).as(f + " returns a new map").isNotSameAs(in);
            assertThat(out.width()).isEqualTo(w);
            assertThat(out.height()).isEqualTo(h);
            assertThat(tf.apply(in)).as(f + " deterministic").isEqualTo(out);
            for (float v : out.data()) assertThat(v).as(f + " height range").isBetween(0f, 1f);
            if (f instanceof NormalMapFilter nm) checkNormals(nm.normals(in), w, h, f);
        }
    }

    @ParameterizedTest(name = "{0}x{1}")
    @CsvSource({"1,1", "7,5", "32,17"})
    void normal_filters_keep_size_and_input_and_unit_length(int w, int h) {
        for (Filter f : filters()) {
            if (!(f instanceof NormalsFilter nf)) continue;
            NormalMap in = new NormalMapFilter().normals(TestFields.randomHeight(w, h, 3));
            NormalMap before = in.copy();
            NormalMap out = nf.apply(in);
            assertThat(in).isEqualTo(before);
            assertThat(nf.apply(in)).isEqualTo(out);
            checkNormals(out, w, h, f);
        }
    }

    private static void checkNormals(NormalMap n, int w, int h, Filter f) {
        assertThat(n.width()).isEqualTo(w);
        assertThat(n.height()).isEqualTo(h);
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++) {
                double len = Math.sqrt(n.x(x, y) * n.x(x, y) + n.y(x, y) * n.y(x, y) + n.z(x, y) * n.z(x, y));
                assertThat(len).as(f + " normal length at " + x + "," + y).isCloseTo(1.0, org.assertj.core.api.Assertions.within(1e-5));
                assertThat(n.z(x, y)).as(f + " normal points out of the canvas").isGreaterThan(0f);
            }
    }

    @org.junit.jupiter.api.Test
    void parameters_round_trip_through_the_description() {
        for (Filter f : filters()) {
            FilterType<?> type = f.type();
            assertThat(Filters.byName(type.name())).isSameAs(type);
            assertThat(type.create(type.valuesOf(f))).as(f.toString()).isEqualTo(f);
            for (Param p : type.params()) {
                Object v = type.valuesOf(f).get(p.name());
                assertThat(p.parse(p.format(v))).as(p.name()).isEqualTo(v);
            }
        }
    }
}
