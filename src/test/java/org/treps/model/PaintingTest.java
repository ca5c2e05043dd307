package org.treps.model;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.List;
import org.junit.jupiter.api.Test;

class PaintingTest {
    private final RgbaImage image = new RgbaImage(4, 3);

    @Test void a_plain_image_is_told_apart_from_a_stroke_file_without_strokes() {
        Painting plain = Painting.ofImage("photo", null, image);
        Painting unpainted = new Painting("canvas", null, 4, 3, () -> image, StrokeSource.inMemory(List.of(), 0));

        assertThat(plain.isPlainImage()).isTrue();
        assertThat(plain.hasStrokes()).isFalse();
        assertThat(unpainted.isPlainImage()).isFalse();
        assertThat(unpainted.hasStrokes()).isFalse();
    }

    @Test void a_colour_image_of_another_size_is_refused_when_first_asked_for() {
        Painting p = new Painting("odd", null, 5, 3, () -> image, StrokeSource.EMPTY);
        assertThatThrownBy(p::colour).isInstanceOf(BadInputException.class).hasMessageContaining("4x3").hasMessageContaining("5x3");
    }
}
