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
