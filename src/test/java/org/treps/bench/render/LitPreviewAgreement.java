package org.treps.bench.render;

import java.io.IOException;
import java.nio.file.Path;
import org.treps.compose.BuildOptions;
import org.treps.compose.Surface;
import org.treps.compose.SurfaceBuilder;
import org.treps.compose.relief.ReliefDepth;
import org.treps.filters.FilterChain;
import org.treps.io.PaintingFiles;
import org.treps.io.chain.ChainPresets;
import org.treps.model.Painting;
import org.treps.model.RgbaImage;
import org.treps.render.Lighting;
import org.treps.render.Relief;
import org.treps.render.ReliefMaps;
import org.treps.render.RenderMode;
import org.treps.render.Shading;
import org.treps.render.reference.CancelToken;
import org.treps.render.reference.HorizonRenderer;
import org.treps.render.reference.ReferenceRenderer;

/**
 * How far the Lit preview's fast path (horizon-map shadows) is from the ray-marched CPU reference on the 1024x768
 * sample (Standard chain, shadows and occlusion, Phong), under the default light and the raking mode, and how long
 * each took: the mean channel difference in levels and the share of pixels more than 8 levels apart
 * (docs/performance.md, "The designer's Lit preview"). About 30 s of CPU for the two reference renders:
 * <pre>java -cp target/test-classes:target/classes:DEPS org.treps.bench.render.LitPreviewAgreement</pre>
 */
public final class LitPreviewAgreement {
    public static void main(String[] args) throws IOException {
        Painting p = PaintingFiles.open(Path.of("samples", "astronaut-strokes"));
        FilterChain chain = ChainPresets.load("standard");
        Surface s = SurfaceBuilder.build(p, chain, BuildOptions.defaults());
        double depth = ReliefDepth.of(chain);
        ReliefMaps relief = ReliefMaps.bake(s.heightMap(), depth);
        for (Lighting l : new Lighting[] {Lighting.defaults(), Lighting.defaults().withMode(RenderMode.DEFAULT.withKind(RenderMode.Kind.RAKING))}) {
            long t0 = System.nanoTime();
            RgbaImage reference = ReferenceRenderer.render(p.colour(), s.normalMap(), s.heightMap(), depth, Relief.DEFAULT, Shading.PHONG, l);
            long t1 = System.nanoTime();
            RgbaImage fast = HorizonRenderer.render(p.colour(), s.normalMap(), relief, Relief.DEFAULT, Shading.PHONG, l, new CancelToken());
            long t2 = System.nanoTime();
            double sum = 0;
            int outliers = 0, n = reference.pixels().length;
            for (int i = 0; i < n; i++) {
                int a = reference.pixels()[i], b = fast.pixels()[i], worst = 0;
                for (int shift = 0; shift <= 16; shift += 8) {
                    int d = Math.abs((a >> shift & 0xff) - (b >> shift & 0xff));
                    sum += d / 3.0;
                    worst = Math.max(worst, d);
                }
                if (worst > 8) outliers++;
            }
            System.out.printf("%-8s mean %.2f levels, %.2f %% of pixels over 8 apart; reference %.1f s, fast path %.2f s (bake excluded)%n",
                    l.mode().kind().cliName(), sum / n, 100.0 * outliers / n, (t1 - t0) / 1e9, (t2 - t1) / 1e9);
        }
    }
}
