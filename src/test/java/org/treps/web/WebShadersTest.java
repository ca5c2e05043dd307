package org.treps.web;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;
import org.treps.render.ShaderSource;
import org.treps.render.Shading;

/** The page's shaders are the desktop's, translated: every line of lit.glsl and modes.glsl reaches them. */
class WebShadersTest {
    @Test void everyLineOfTheSharedLightingReachesEachModel() {
        for (Shading s : WebShaders.MODELS) {
            String es = WebShaders.fragment(s);
            assertThat(es).startsWith("#version 300 es\n").contains("out vec4 " + WebShaders.FRAGMENT_OUT + ";");
            assertThat(es).doesNotContain("texture2D").doesNotContain("varying").doesNotContain("gl_FragColor");
            for (String file : new String[] {"lit.glsl", "modes.glsl", s.shaderName() + ".frag"}) {
                for (String line : ShaderSource.read(file).split("\n")) {
                    if (line.startsWith("#version") || line.startsWith("#include")) continue;
                    String translated = line.replaceAll("\\btexture2D\\s*\\(", "texture(").replaceAll("\\bvarying\\b", "in")
                            .replaceAll("\\bgl_FragColor\\b", WebShaders.FRAGMENT_OUT);
                    assertThat(es).as(file + " line: " + line).contains(translated);
                }
            }
        }
    }

    @Test void theVertexShaderDeclaresWhatTheFixedFunctionGave() {
        String v = WebShaders.vertex();
        assertThat(v).startsWith("#version 300 es\n").doesNotContain("gl_Vertex").doesNotContain("gl_MultiTexCoord0")
                .doesNotContain("gl_ModelViewProjectionMatrix").contains("in vec4 trepsVertex;").contains("uniform mat4 trepsModelViewProjection;")
                .contains("out vec2 texCoord;").contains("gl_Position");
    }
}
