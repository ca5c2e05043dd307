package org.treps.render;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.treps.cli.Cli;
import org.treps.io.ImageFiles;
import org.treps.model.RgbaImage;
import org.treps.web.Chromium;

/**
 * The sample's page as exported by default (the horizons rounded to fit 8 MB) casts the shadows OSMesa casts from the
 * desktop's 8-bit horizons, within the GPU hosts' tolerance, under a low light that makes long shadows: the page
 * at one pixel per texel against {@code treps render} of the same painting and light.
 */
class WebSampleShadowsTest {
    static final String SAMPLE = "samples/astronaut-strokes";   // 1024x768: the largest sample, the one held to 8 MB
    static final String LOW = "-0.15,0.3,0.12";

    @TempDir Path dir;

    @Test void theDefaultPageWithinEightMegabytesCastsTheDesktopsShadows() throws Exception {
        Chromium.assumeAvailable();
        Path page = dir.resolve("page");
        Cli web = Cli.run("web", SAMPLE, "--out", page.toString());
        assertThat(web.code()).as(web.toString()).isZero();
        assertThat(weight(page)).as("the sample's folder, bytes").isLessThanOrEqualTo(8_000_000L);
        String[][] views = {{"default", "light=" + LOW}, {"raking", "light=" + LOW + "&mode=raking"}};
        List<java.util.Map<String, Object>> steps = new java.util.ArrayList<>();
        for (String[] v : views) {
            steps.add(Chromium.step("hash", "hash", v[1]));
            steps.add(Chromium.step("pixels"));
        }
        Chromium.Page p = Chromium.open(page.resolve("index.html").toUri().toString(), 1024, 768, steps, List.of(), dir);
        assertThat(p.errors()).isEmpty();
        for (int i = 0; i < views.length; i++) {
            Path osmesa = dir.resolve(views[i][0] + ".png");
            Cli render = Cli.run("render", SAMPLE, "--light", LOW, "--mode", views[i][0], "--out", osmesa.toString());
            assertThat(render.code()).as(render.toString()).isZero();
            RgbaImage expected = ImageFiles.read(osmesa);
            ReliefRenderingTest.assertClose("web-sample-low-light-" + views[i][0], expected, p.image(2 * i + 1));
        }
    }

    private static long weight(Path folder) throws IOException {
        try (Stream<Path> files = Files.list(folder)) {
            long sum = 0;
            for (Path f : files.toList()) sum += Files.size(f);
            return sum;
        }
    }
}
