package org.treps.rti;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.treps.model.RgbaImage;
import org.treps.render.Lighting;
import org.treps.render.RenderMode;
import org.treps.render.Shading;
import org.treps.render.reference.ReferenceRenderer;

/**
 * Issue 13: specular enhancement, diffuse gain and raking light must visibly differ from the default shading on the
 * bundled sample (samples/astronaut-strokes, Standard chain), each with its default parameters and the default light.
 * "Visibly": the mean difference over every pixel and channel is above 25 levels, and more than half of the pixels
 * change by more than 16 levels in some channel (measured 15 Dec 2026: 57.8 / 95 %, 52.3 / 86 %, 74.2 / 89 %).
 * The CPU reference draws them; InspectionModesTest and ViewerModesTest hold the GPU hosts to it. It lives beside the
 * RTI tests to share their build of the sample.
 */
class SampleInspectionModesTest {
    static final double MIN_MEAN_LEVELS = 25, MIN_SHARE_CHANGED = 0.5;
    static final int CHANGED_LEVELS = 16;

    @Test void specularEnhancementDiffuseGainAndRakingVisiblyDifferFromDefaultOnTheSample() {
        RtiSurfaces.Surface s = RtiSurfaces.sample();
        RgbaImage plain = ReferenceRenderer.render(s.colour(), s.normals(), Shading.PHONG, Lighting.defaults());
        for (RenderMode.Kind kind : List.of(RenderMode.Kind.SPECULAR_ENHANCEMENT, RenderMode.Kind.DIFFUSE_GAIN, RenderMode.Kind.RAKING)) {
            RgbaImage m = ReferenceRenderer.render(s.colour(), s.normals(), Shading.PHONG,
                    Lighting.defaults().withMode(RenderMode.DEFAULT.withKind(kind)));
            double sum = 0;
            int changed = 0;
            for (int i = 0; i < m.pixels().length; i++) {
                int worst = 0;
                for (int shift = 0; shift <= 16; shift += 8) {
                    int d = Math.abs((m.pixels()[i] >> shift & 0xff) - (plain.pixels()[i] >> shift & 0xff));
                    sum += d;
                    worst = Math.max(worst, d);
                }
                if (worst > CHANGED_LEVELS) changed++;
            }
            double mean = sum / (3.0 * m.pixels().length), share = changed / (double) m.pixels().length;
            assertThat(mean).as("%s: mean difference from default, levels", kind.cliName()).isGreaterThan(MIN_MEAN_LEVELS);
            assertThat(share).as("%s: share of pixels changed by more than %d levels", kind.cliName(), CHANGED_LEVELS).isGreaterThan(MIN_SHARE_CHANGED);
        }
    }
}
