package org.treps.cli;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.treps.model.BadInputException;
import org.treps.render.Light;

/** The CLI's text forms of lights, eyes and sizes. */
class LightOptionsTest {
    @Test void parsesLightsColoursAndSizes() {
        assertThat(LightOptions.position(" 0.25, -1 ,3")).containsExactly(0.25, -1, 3);
        assertThat(LightOptions.colour("#ff8000")).containsExactly(1, 128 / 255.0, 0);
        assertThat(LightOptions.size("1920x1080")).containsExactly(1920, 1080);
        List<Light> lights = LightOptions.lights(List.of("0,0,1", "1,1,1"), List.of("#0000ff"), Light.white(0, 0, 1));
        assertThat(lights).extracting(Light::blue).containsExactly(1.0, 1.0);
        assertThat(lights).extracting(Light::red).containsExactly(0.0, 0.0);
        assertThatThrownBy(() -> LightOptions.position("1,2")).isInstanceOf(BadInputException.class).hasMessageContaining("X,Y,Z");
        assertThatThrownBy(() -> LightOptions.position("1,NaN,2")).isInstanceOf(BadInputException.class);
        assertThatThrownBy(() -> LightOptions.colour("#12345")).isInstanceOf(BadInputException.class);
        assertThatThrownBy(() -> LightOptions.size("0x5")).isInstanceOf(BadInputException.class);
        assertThatThrownBy(() -> LightOptions.lights(List.of("0,0,1", "0,0,1", "0,0,1", "0,0,1", "0,0,1"), List.of(), Light.white(0, 0, 1)))
                .isInstanceOf(BadInputException.class).hasMessageContaining("at most 4");
        assertThat(LightOptions.point("--eye", "0.1,0.5,2", "0.5,0.5,2")).containsExactly(0.1, 0.5, 2);
        assertThatThrownBy(() -> LightOptions.point("--eye", "x,1,2", "0.5,0.5,2")).isInstanceOf(BadInputException.class)
                .hasMessageStartingWith("--eye 'x,1,2'");
    }
}
