package org.treps.io.chain;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.treps.filters.Blur;
import org.treps.filters.DifferenceOfGaussians;
import org.treps.filters.EdgeDetector;
import org.treps.filters.Filter;
import org.treps.filters.FilterChain;
import org.treps.filters.FilterType;
import org.treps.filters.Filters;
import org.treps.filters.Grayscale;
import org.treps.filters.Invert;
import org.treps.filters.NormalMapFilter;
import org.treps.filters.NormalsFilter;
import org.treps.filters.PaintBuildup;
import org.treps.filters.Param;
import org.treps.filters.StrokeFilter;
import org.treps.filters.TextureFilter;
import org.treps.model.BadInputException;

class ChainFilesTest {
    @TempDir Path dir;

    /** Each filter at its defaults and with each parameter moved to another valid value. */
    static List<Filter> variantsOfEveryFilter() {
        List<Filter> out = new ArrayList<>();
        for (FilterType<?> t : Filters.all()) {
            out.add(t.defaults());
            for (Param p : t.params()) {
                Object other = switch (p.kind()) {
                    case INT -> (int) p.max();
                    case DOUBLE -> p.min() + (p.max() - p.min()) * 0.3;
                    case BOOLEAN -> !(Boolean) p.defaultValue();
                    case ENUM -> p.enumType().getEnumConstants()[p.enumType().getEnumConstants().length - 1];
                };
                Map<String, Object> values = new HashMap<>(t.valuesOf(t.defaults()));
                values.put(p.name(), other);
                try {
                    out.add(t.create(values));
                } catch (IllegalArgumentException combinationNotAllowed) {
                    // e.g. sigmaSmall moved above sigmaLarge: not a chain anyone can write
                }
            }
        }
        return out;
    }

    @Test
    void every_filter_round_trips_with_every_parameter() {
        int checked = 0;
        for (Filter f : variantsOfEveryFilter()) {
            List<StrokeFilter> strokes = f instanceof StrokeFilter s && f.type().stroke() ? List.of(s) : List.of();
            List<TextureFilter> texture = new ArrayList<>();
            if (f instanceof TextureFilter t && f.type().texture()) texture.add(t);
            if (f instanceof NormalsFilter n) texture.add(0, new NormalMapFilter());
            FilterChain chain = new FilterChain(strokes, texture, 0.37);
            String xml = ChainFiles.toXml(chain);
            assertThat(ChainFiles.fromXml(xml, null)).as(xml).isEqualTo(chain);
            checked++;
        }
        assertThat(checked).isGreaterThan(Filters.all().size() * 2);
    }

    @Test
    void empty_chain_round_trips_through_a_file() throws Exception {
        Path file = dir.resolve("empty.xml");
        ChainFiles.write(FilterChain.EMPTY, file);
        assertThat(ChainFiles.read(file)).isEqualTo(FilterChain.EMPTY);
        assertThat(Files.readString(file.toAbsolutePath())).contains("version=\"1\"");
    }

    @Test
    void switched_off_filters_round_trip_switched_off_and_old_files_read_as_switched_on() throws Exception {
        FilterChain chain = new FilterChain(List.of(new Grayscale(), new Blur(), new PaintBuildup()),
                List.of(new Invert(), new NormalMapFilter(), new Invert()), 0.4, Set.of(1), Set.of(0, 2));
        Path file = dir.resolve("off.xml");
        ChainFiles.write(chain, file);
        String xml = Files.readString(file);
        assertThat(xml.split("enabled=\"false\"", -1)).as(xml).hasSize(4);
        assertThat(xml).doesNotContain("enabled=\"true\"").contains("version=\"1\"");
        FilterChain back = ChainFiles.read(file);
        assertThat(back).isEqualTo(chain);
        assertThat(back.strokeEnabled(1)).isFalse();
        assertThat(back.strokeEnabled(0)).isTrue();
        assertThat(back.textureEnabled(1)).isTrue();
        // a file written before the attribute existed: every filter on
        FilterChain old = ChainFiles.fromXml("<chain version=\"1\"><strokes><filter name=\"Blur\"/></strokes></chain>", null);
        assertThat(old.hasDisabled()).isFalse();
        assertThat(ChainFiles.fromXml("<chain version=\"1\"><strokes><filter name=\"Blur\" enabled=\"true\"/></strokes></chain>", null))
                .isEqualTo(old);
        assertError("<chain version=\"1\"><strokes><filter name=\"Blur\" enabled=\"no\"/></strokes></chain>",
                "<strokes> <filter name=\"Blur\">: enabled 'no' is neither true nor false");
    }

    @Test
    void a_switched_off_filter_is_exempt_from_the_normal_map_order_rule() throws Exception {
        // Invert after NormalMap is refused when on, kept when off (a designer parked it there)
        FilterChain parked = new FilterChain(List.of(), List.of(new NormalMapFilter(), new Invert()), 0.5, Set.of(), Set.of(1));
        assertThat(ChainFiles.fromXml(ChainFiles.toXml(parked), null)).isEqualTo(parked);
        assertThat(parked.enabledOnly().textureFilters()).containsExactly(new NormalMapFilter());
    }

    @Test
    void writing_over_an_input_is_refused() {
        Path file = dir.resolve("in.xml");
        ChainFiles.write(FilterChain.EMPTY, file);
        assertThatThrownBy(() -> ChainFiles.write(FilterChain.EMPTY, file, file)).isInstanceOf(BadInputException.class)
                .hasMessageContaining("refusing to overwrite an input");
    }

    @Test
    void the_four_presets_load_with_the_seed_s_filters() {
        FilterChain standard = ChainPresets.load("standard");
        assertThat(standard.strokeFilters()).hasExactlyElementsOfTypes(Grayscale.class, EdgeDetector.class, PaintBuildup.class);
        assertThat(standard.textureFilters()).hasExactlyElementsOfTypes(NormalMapFilter.class);
        FilterChain simple = ChainPresets.load("Simple");
        assertThat(simple.strokeFilters()).isEmpty();
        assertThat(simple.textureFilters()).hasExactlyElementsOfTypes(Grayscale.class, NormalMapFilter.class);
        FilterChain fast = ChainPresets.load("fast");
        assertThat(fast.strokeFilters()).hasExactlyElementsOfTypes(Grayscale.class);
        FilterChain complex = ChainPresets.load("complex");
        assertThat(complex.strokeFilters()).hasExactlyElementsOfTypes(Grayscale.class, DifferenceOfGaussians.class, PaintBuildup.class);
        assertThat(complex.textureFilters()).hasExactlyElementsOfTypes(NormalMapFilter.class, Blur.class);
        for (String name : ChainPresets.names()) assertThat(ChainFiles.fromXml(ChainFiles.toXml(ChainPresets.load(name)), null)).isEqualTo(ChainPresets.load(name));
        assertThatThrownBy(() -> ChainPresets.load("fancy")).hasMessageContaining("presets are standard, simple, fast, complex");
    }

    @Test
    void malformed_files_name_the_element_and_the_problem() {
        assertError("<chain strokeAlpha=\"0.5\"/>", "<chain>: the version attribute is missing");
        assertError("<chain version=\"7\"/>", "<chain>: version 7 is not one this TRePS reads");
        assertError("<chain version=\"1\" strokeAlpha=\"lots\"/>", "<chain>: strokeAlpha 'lots' is not a number");
        assertError("<chain version=\"1\" strokeAlpha=\"2\"/>", "<chain>: strokeAlpha: 2.0 lies outside 0..1");
        assertError("<chain version=\"1\"><strokes><filter name=\"Blurr\"/></strokes></chain>", "<strokes> filter 1: unknown filter 'Blurr'; known filters are Grayscale");
        assertError("<chain version=\"1\"><strokes><filter name=\"Blur\"><param name=\"level\" value=\"99\"/></filter></strokes></chain>",
                "<strokes> <filter name=\"Blur\">: parameter level: 99 lies outside 1..32");
        assertError("<chain version=\"1\"><strokes><filter name=\"Blur\"><param name=\"radius\" value=\"2\"/></filter></strokes></chain>",
                "<strokes> <filter name=\"Blur\">: unknown parameter 'radius'; it takes level, weighting");
        assertError("<chain version=\"1\"><texture><filter name=\"PaintBuildup\"/></texture></chain>", "<texture>: PaintBuildup runs only on strokes");
        assertError("<chain version=\"1\"><strokes><filter name=\"NormalMap\"/></strokes></chain>", "<strokes>: NormalMap cannot run on strokes");
        assertError("<chain version=\"1\"><texture><filter name=\"NormalMap\"/><filter name=\"Invert\"/></texture></chain>",
                "<chain>: Invert follows NormalMap but cannot act on a normal map");
        assertError("<chain version=\"1\">\n<colours/>\n</chain>", "line 2: unexpected element 'colours'");
        assertError("<chain version=\"1\" colour=\"red\"/>", "line 1: unexpected attribute 'colour'");
        assertError("<chain version=\"1\"><strokes><filter name=\"Blur\"><param name=\"level\"/></filter></strokes></chain>",
                "parameter 'level' has no value attribute");
        assertError("<chain version=\"1\"", "not a chain file");
        assertError("", "chain file is empty");
    }

    @ParameterizedTest
    @ValueSource(strings = {"xxe.xml", "billion-laughs.xml", "external-dtd.xml", "utf16-doctype.xml"})
    void parser_attacks_are_refused_before_parsing(String name) throws Exception {
        Path file = dir.resolve(name);
        try (InputStream in = getClass().getResourceAsStream("/chain/" + name)) {
            Files.write(file, in.readAllBytes());
        }
        assertThatThrownBy(() -> ChainFiles.read(file)).isInstanceOf(BadInputException.class)
                .hasMessageStartingWith(file.toString())
                .satisfies(e -> assertThat(e.getMessage()).containsAnyOf("DOCTYPE declarations are not allowed", "must be UTF-8"));
    }

    private void assertError(String xml, String expected) {
        Path file = dir.resolve("bad.xml");
        try {
            Files.writeString(file, xml);
        } catch (java.io.IOException e) {
            throw new java.io.UncheckedIOException(e);
        }
        assertThatThrownBy(() -> ChainFiles.read(file)).isInstanceOf(BadInputException.class)
                .hasMessageStartingWith(file + ": ").hasMessageContaining(expected);
    }
}
