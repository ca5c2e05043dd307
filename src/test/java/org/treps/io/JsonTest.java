package org.treps.io;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.Arrays;
import java.util.List;
import java.util.Map;
import java.util.Random;
import org.junit.jupiter.api.Test;

/** Json writes what it reads back: strings of any content, doubles to the bit, names in order; and refuses what is not JSON. */
class JsonTest {
    /** Quotes, backslashes, every control character, non-ASCII (a surrogate pair too) and the JavaScript line separators. */
    private static final String AWKWARD;
    static {
        StringBuilder b = new StringBuilder("say \"hi\" \\ back\\slash / ");
        for (char c = 0; c < 0x20; c++) b.append(c);
        AWKWARD = b.append("\u007f café 漢字 \uD83C\uDFA8 \u2028\u2029 </script> & ' =").toString();
    }

    @Test void strings_of_any_content_survive_a_round_trip() {
        Map<String, Object> tree = Json.object("plain", "x", AWKWARD, AWKWARD, "list", List.of(AWKWARD, "", "\u0000"));
        assertThat(Json.read(Json.write(tree))).isEqualTo(tree);
        assertThat(Json.read(Json.writeCompact(tree))).isEqualTo(tree);
    }

    @Test void written_text_has_no_raw_control_characters_and_keeps_non_ascii() {
        String text = Json.writeCompact(List.of(AWKWARD));
        assertThat(text.chars().filter(c -> c < 0x20)).isEmpty();
        assertThat(text).contains("café 漢字 \uD83C\uDFA8").contains("\\\"hi\\\"").contains("\\n").contains("\\u0001");
    }

    @Test void escapes_written_by_others_are_read_as_json_means_them() {
        // the hand-written parser before this one read "\n" as "n" and "\u00e9" as "u00e9"
        assertThat(Json.read("[\"a\\nb\", \"caf\\u00e9\", \"\\t\\/\\\\\\\"\", \"\\ud83c\\udfa8\"]"))
                .isEqualTo(List.of("a\nb", "café", "\t/\\\"", "\uD83C\uDFA8"));
    }

    @Test void doubles_survive_to_the_last_bit_and_floats_as_their_exact_double() {
        Random r = new Random(7);
        double[] v = new double[200];
        for (int i = 0; i < v.length; i++) {
            // any finite bit pattern: subnormals, huge exponents, negative zero
            do v[i] = Double.longBitsToDouble(r.nextLong()); while (!Double.isFinite(v[i]));
        }
        v[0] = 0.1 + 0.2;
        v[1] = Double.MIN_VALUE;
        v[2] = -Double.MAX_VALUE;
        List<?> back = (List<?>) Json.read(Json.write(v));
        assertThat(back.stream().mapToDouble(o -> (Double) o).toArray()).containsExactly(v);
        float f = 0.1f;
        assertThat(Json.read(Json.writeCompact(new float[] {f}))).isEqualTo(List.of((double) f));
        assertThat(Json.writeCompact(List.of(3, 4L, 2.5))).isEqualTo("[3,4,2.5]");
    }

    @Test void names_keep_their_order_and_nested_trees_their_shape() {
        Map<String, Object> tree = Json.object("z", 1, "a", Json.object("m", List.of(true, false), "n", null), "b", List.of());
        Object back = Json.read(Json.write(tree));
        assertThat(List.copyOf(((Map<?, ?>) back).keySet())).isEqualTo(List.of("z", "a", "b"));
        assertThat(back).isEqualTo(Json.object("z", 1.0, "a", Json.object("m", List.of(true, false), "n", null), "b", List.of()));
        assertThat(Json.write(Json.object("a", 1))).isEqualTo("{\n  \"a\": 1\n}\n");
    }

    @Test void what_is_not_json_is_refused_with_where() {
        for (String bad : List.of("", "{", "{\"a\": 1,}", "[1 2]", "{a: 1}", "'x'", "[NaN]", "{\"a\": 1} x", "[\"\\x\"]", "[01]",
                "{\"a\": 1, \"a\": 2}", "[" + "[".repeat(300) + "]".repeat(301)))
            assertThatThrownBy(() -> Json.read(bad)).as(bad).isInstanceOf(IllegalArgumentException.class);
        assertThatThrownBy(() -> Json.read("{\"a\": [1, }")).hasMessageContaining("line 1 column");
    }

    @Test void values_without_json_are_refused_when_written() {
        assertThatThrownBy(() -> Json.write(List.of(Double.NaN))).isInstanceOf(IllegalArgumentException.class);
        assertThatThrownBy(() -> Json.write(List.of(new Object()))).isInstanceOf(IllegalArgumentException.class);
        assertThatThrownBy(() -> Json.write(Map.of(1, 2))).isInstanceOf(IllegalArgumentException.class);
        assertThatThrownBy(() -> Json.object("a", 1, "a", 2)).isInstanceOf(IllegalArgumentException.class);
        assertThat(Arrays.asList(Json.write(Json.object("a", null)).split("\n"))).contains("  \"a\": null");
    }
}
