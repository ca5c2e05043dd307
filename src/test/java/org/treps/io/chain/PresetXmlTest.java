package org.treps.io.chain;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;
import java.util.Set;
import org.junit.jupiter.api.Test;
import org.treps.filters.Filter;
import org.treps.filters.FilterChain;
import org.treps.filters.NormalMapFilter;
import org.treps.filters.NormalsFilter;
import org.treps.filters.StrokeFilter;
import org.treps.filters.TextureFilter;

/** The presets' StAX reader against Simple XML, the reader of every other chain file: the same chains, field for field. */
class PresetXmlTest {
    private static FilterChain bySimpleXml(String xml) {
        return ChainFiles.fromXml(xml, null);
    }

    private static FilterChain byPresetXml(String xml) {
        return ChainFiles.toChain(PresetXml.read(xml.getBytes(StandardCharsets.UTF_8), "test.xml"), null);
    }

    @Test
    void every_preset_reads_as_simple_xml_reads_it() throws Exception {
        for (String name : ChainPresets.names()) {
            String xml;
            try (InputStream in = ChainPresets.class.getResourceAsStream("presets/" + name + ".xml")) {
                xml = new String(in.readAllBytes(), StandardCharsets.UTF_8);
            }
            FilterChain simple = bySimpleXml(xml);
            assertThat(simple.strokeFilters().size() + simple.textureFilters().size()).as(name).isPositive();
            assertThat(byPresetXml(xml)).as(name).isEqualTo(simple);
            assertThat(ChainPresets.load(name)).as(name).isEqualTo(simple);
        }
    }

    /** Every filter with every parameter moved, some switched off, as ChainFiles writes them: a preset may hold any of them. */
    @Test
    void every_chain_the_writer_writes_reads_as_simple_xml_reads_it() {
        int checked = 0;
        for (Filter f : ChainFilesTest.variantsOfEveryFilter()) {
            List<StrokeFilter> strokes = f instanceof StrokeFilter s && f.type().stroke() ? List.of(s) : List.of();
            List<TextureFilter> texture = new ArrayList<>();
            if (f instanceof TextureFilter t && f.type().texture()) texture.add(t);
            if (f instanceof NormalsFilter n) texture.add(0, new NormalMapFilter());
            Set<Integer> off = checked % 3 == 0 && !strokes.isEmpty() ? Set.of(0) : Set.of();
            String xml = ChainFiles.toXml(new FilterChain(strokes, texture, 0.37, off, Set.of()));
            assertThat(byPresetXml(xml)).as(xml).isEqualTo(bySimpleXml(xml));
            checked++;
        }
        assertThat(checked).isGreaterThan(20);
    }

    @Test
    void what_it_does_not_know_is_a_build_error_naming_the_resource() {
        assertThatThrownBy(() -> byPresetXml("<chain version=\"1\"><strokes><filter name=\"Blur\" colour=\"red\"/></strokes></chain>"))
                .isInstanceOf(IllegalStateException.class).hasMessageContaining("test.xml").hasMessageContaining("attribute colour of <filter>");
        assertThatThrownBy(() -> byPresetXml("<chain version=\"1\"><layers/></chain>"))
                .isInstanceOf(IllegalStateException.class).hasMessageContaining("element <layers>");
        assertThatThrownBy(() -> byPresetXml("<chain version=\"1\"><strokes>Blur</strokes></chain>"))
                .isInstanceOf(IllegalStateException.class).hasMessageContaining("text where a tag belongs");
        assertThatThrownBy(() -> byPresetXml("<chain version=\"1\"><strokes>"))
                .isInstanceOf(IllegalStateException.class).hasMessageContaining("test.xml");
        // the checks after parsing are ChainFiles', the same as a user file's
        assertThatThrownBy(() -> byPresetXml("<chain><strokes/></chain>")).hasMessageContaining("the version attribute is missing");
    }
}
