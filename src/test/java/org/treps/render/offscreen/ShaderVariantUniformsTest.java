package org.treps.render.offscreen;

import static org.assertj.core.api.Assertions.assertThat;
import static org.lwjgl.opengl.GL20.*;

import java.nio.IntBuffer;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;
import java.util.TreeSet;
import java.util.stream.Collectors;
import org.junit.jupiter.api.Test;
import org.lwjgl.system.MemoryStack;
import org.treps.model.HeightMap;
import org.treps.render.CanvasSpace;
import org.treps.render.Light;
import org.treps.render.Lighting;
import org.treps.render.Relief;
import org.treps.render.ReliefMaps;
import org.treps.render.RenderMode;
import org.treps.render.ShaderSource;
import org.treps.render.ShaderVariant;
import org.treps.render.Shading;
import org.treps.render.Uniforms;
import org.treps.render.Varnish;

/**
 * Every shader variant compiles, and {@link Uniforms} names exactly the uniforms its program keeps active: a name
 * the compiler dropped makes Java 3D print "Attribute name lookup failed" each frame, and a missing one leaves a
 * uniform at 0. The set GL reports is the compiler's own (Mesa's, as under Java 3D on llvmpipe).
 */
class ShaderVariantUniformsTest {
    @Test void everyVariantCompilesAndNamesExactlyItsActiveUniforms() {
        ReliefMaps maps = ReliefMaps.bake(new HeightMap(16, 12, new float[16 * 12]), 4);
        CanvasSpace space = CanvasSpace.of(16, 12);
        Set<ShaderVariant> seen = new LinkedHashSet<>();
        try (OffscreenRenderer r = OffscreenRenderer.open()) {
            for (Shading s : List.of(Shading.FLAT, Shading.PHONG, Shading.BLINN_PHONG, Shading.COOK_TORRANCE))
                for (RenderMode.Kind kind : RenderMode.Kind.values())
                    for (int relief = 0; relief < 8; relief++)
                        for (boolean coat : new boolean[] {false, true}) {
                            // the full matrix for Phong; the other models share lit.glsl, so their own part is what differs
                            if (s != Shading.PHONG && (relief != 0 && relief != 7 || kind != RenderMode.Kind.DEFAULT && kind != RenderMode.Kind.UNSHARP)) continue;
                            Relief rel = new Relief((relief & 1) != 0, 0.02, (relief & 2) != 0, (relief & 4) != 0 ? new Relief.Eye(0.2, 0.3, 1) : null);
                            Lighting l = Lighting.defaults().withLights(List.of(Light.white(0.3, 0.3, 0.6), Light.warm(0.8, 0.7, 0.4)))
                                    .withMode(RenderMode.DEFAULT.withKind(kind)).withVarnish(coat ? Varnish.NONE.withGloss(0.5) : Varnish.NONE);
                            ShaderVariant v = ShaderVariant.of(s, l, rel);
                            if (!seen.add(v)) continue;
                            Set<String> expected = Uniforms.of(v, l, space, rel, maps).stream().map(Uniforms.Value::name)
                                    .collect(Collectors.toCollection(TreeSet::new));
                            assertThat(active(ShaderProgram.compile(s, ShaderSource.vertex(), v.fragmentSource()))).as(v.toString()).isEqualTo(expected);
                        }
        }
        assertThat(seen).hasSizeGreaterThan(40);
    }

    private static Set<String> active(ShaderProgram p) {
        Set<String> names = new TreeSet<>();
        try (MemoryStack stack = MemoryStack.stackPush()) {
            IntBuffer size = stack.mallocInt(1), type = stack.mallocInt(1);
            int n = glGetProgrami(p.id(), GL_ACTIVE_UNIFORMS);
            for (int i = 0; i < n; i++) {
                String name = glGetActiveUniform(p.id(), i, size, type).replace("[0]", "");
                if (!name.startsWith("gl_")) names.add(name);   // built-in state, not a host uniform
            }
        } finally {
            p.delete();
        }
        return names;
    }
}
