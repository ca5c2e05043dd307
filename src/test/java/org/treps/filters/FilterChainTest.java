package org.treps.filters;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.List;
import org.junit.jupiter.api.Test;

class FilterChainTest {
    @Test
    void only_normal_capable_filters_may_follow_the_normal_map() {
        assertThat(new FilterChain(List.of(), List.of(new NormalMapFilter(), new Blur())).normalMapFilter()).isEqualTo(new NormalMapFilter());
        assertThatThrownBy(() -> new FilterChain(List.of(), List.of(new NormalMapFilter(), new Invert())))
                .hasMessageContaining("Invert follows NormalMap");
        assertThatThrownBy(() -> new FilterChain(List.of(), List.of(new NormalMapFilter(), new NormalMapFilter())))
                .hasMessageContaining("at most one NormalMap");
    }

    @Test
    void switched_off_positions_must_name_a_filter_and_new_lists_come_switched_on() {
        assertThatThrownBy(() -> new FilterChain(List.of(new Blur()), List.of(), 0.5, java.util.Set.of(1), java.util.Set.of()))
                .hasMessageContaining("disabledStrokes: position 1 lies outside 0..0");
        FilterChain c = new FilterChain(List.of(new Blur(), new Invert()), List.of(new Invert()), 0.5, java.util.Set.of(0), java.util.Set.of(0));
        assertThat(c.enabledOnly()).isEqualTo(new FilterChain(List.of(new Invert()), List.of(), 0.5));
        assertThat(c.withStrokeAlpha(0.2).disabledStrokes()).containsExactly(0);
        assertThat(c.withStrokeFilters(List.of(new Blur())).disabledStrokes()).isEmpty();
        assertThat(c.withStrokeFilters(List.of(new Blur())).disabledTextures()).containsExactly(0);
        assertThat(c.toString()).contains("Blur (off) > Invert");
    }

    @Test
    void stroke_alpha_must_lie_in_0_1() {
        assertThatThrownBy(() -> FilterChain.EMPTY.withStrokeAlpha(1.5)).hasMessageContaining("0..1");
    }

    @Test
    void registry_names_every_filter_once_and_defaults_build() {
        assertThat(Filters.names()).doesNotHaveDuplicates().hasSize(11);
        for (FilterType<?> t : Filters.all()) {
            Filter f = t.defaults();
            assertThat(f.type()).isSameAs(t);
            assertThat(t.filterClass()).isInstanceOf(Class.class);
            assertThat(t.stroke() || t.texture()).isTrue();
            for (Param p : t.params()) assertThat(p.description()).isNotBlank();
        }
    }

    @Test
    void bad_values_name_the_parameter_and_the_range() {
        assertThatThrownBy(() -> Blur.TYPE.param("level").parse("99")).hasMessage("level: 99 lies outside 1..32");
        assertThatThrownBy(() -> Blur.TYPE.param("weighting").parse("median")).hasMessage("weighting: 'median' is not one of box, gaussian");
        assertThatThrownBy(() -> Blur.TYPE.create(java.util.Map.of("radius", 2))).hasMessageContaining("no parameter 'radius'");
    }
}
