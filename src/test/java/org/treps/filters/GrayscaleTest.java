package org.treps.filters;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.treps.model.RgbaImage;

class GrayscaleTest extends FilterContract {
    @Override List<Filter> filters() {
        return List.of(new Grayscale(), new Grayscale(Grayscale.Mode.LUMINANCE));
    }

    private static StrokeField pixel(int argb) {
        return StrokeField.of(new RgbaImage(1, 1, new int[] {argb}), new StrokeInfo(0, 0, 1));
    }

    /** The 16-bit gray fast path gives, for every one of the 65536 samples, what the clamped expression of the general path gives. */
    @Test
    void every_16_bit_gray_sample_becomes_its_fraction_of_65535() {
        char[] samples = new char[65536];
        for (int i = 0; i < samples.length; i++) samples[i] = (char) i;
        float[] gray = Grayscale.Mode.AVERAGE.gray(new org.treps.model.DeepImage(256, 256, 1, samples));
        for (int i = 0; i < samples.length; i++) assertThat(gray[i]).as("sample %d", i).isEqualTo((float) Math.min(1, i * (1.0 / 65535)));
        assertThat(gray[65535]).isEqualTo(1f);
    }

    @Test
    void average_is_the_mean_of_the_channels_times_alpha() {
        assertThat(new Grayscale().apply(pixel(0xFF1E3C5A)).value()[0]).isCloseTo(60 / 255f, within(1e-6f));
        assertThat(new Grayscale().apply(pixel(0x801E3C5A)).value()[0]).isCloseTo(60 / 255f * 128 / 255f, within(1e-6f));
        assertThat(new Grayscale().apply(pixel(0x00FFFFFF)).value()[0]).isZero();
    }

    @Test
    void luminance_uses_rec709_weights_and_becomes_the_stroke_gray() {
        StrokeField out = new Grayscale(Grayscale.Mode.LUMINANCE).apply(pixel(0xFF00FF00));
        assertThat(out.value()[0]).isCloseTo(0.7152f, within(1e-6f));
        assertThat(out.gray()[0]).isEqualTo(out.value()[0]);
    }

    @Test
    void a_height_map_is_already_gray() {
        var h = TestFields.randomHeight(5, 4, 1);
        assertThat(new Grayscale(Grayscale.Mode.LUMINANCE).apply(h)).isEqualTo(h);
    }
}
