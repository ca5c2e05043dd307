package org.treps.render;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.data.Offset.offset;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.treps.model.RoomLight;

/** The room's estimate as a viewer's lights: analytic cases. */
class RoomLightingTest {
    private static final Lighting USER = RoomLighting.withSlots(Lighting.defaults(), 4);
    private static final RoomLight.Lamp LEFT_WARM = new RoomLight.Lamp(-0.6, 0, 0.8, 1, 0.6, 0.3, 0.02);
    private static final RoomLight.Lamp RIGHT_BLUE = new RoomLight.Lamp(0.6, 0.8, 0, 0.7, 0.85, 1, 0.005);

    @Test void theStrongestLampShinesAtFullColourTheOthersByTheirShareAndSpareSlotsAreBlack() {
        Lighting l = RoomLighting.lit(USER, new RoomLight(List.of(RIGHT_BLUE, LEFT_WARM), 0.001, 0.001, 0.001));
        assertThat(l.lights()).hasSize(4);
        Light first = l.lights().get(0), second = l.lights().get(1);
        assertThat(first.directional()).isTrue();
        assertThat(new double[] {first.x(), first.y(), first.z(), first.red(), first.green(), first.blue()})
                .containsExactly(new double[] {-0.6, 0, 0.8, 1, 0.6, 0.3}, offset(1e-12));
        assertThat(new double[] {second.red(), second.green(), second.blue()}).containsExactly(new double[] {0.7 / 4, 0.85 / 4, 1.0 / 4}, offset(1e-12));
        for (Light spare : l.lights().subList(2, 4)) assertThat(spare.rgb()).isZero();
        assertThat(l.diffuse()).isEqualTo(USER.diffuse());
        assertThat(l.specular()).isEqualTo(USER.specular());
    }

    @Test void kaIsTheAmbientsShareWithinItsBounds() {
        double a = 0.002, pa = Math.PI * RoomLight.luminance(a, a, a);
        Lighting l = RoomLighting.lit(USER, new RoomLight(List.of(LEFT_WARM), a, a, a));
        assertThat(l.ambient()).isCloseTo(pa / (pa + 0.02), offset(1e-12));
        assertThat(RoomLighting.lit(USER, new RoomLight(List.of(LEFT_WARM), 0, 0, 0)).ambient()).isEqualTo(RoomLighting.MIN_AMBIENT);
        assertThat(RoomLighting.lit(USER, new RoomLight(List.of(LEFT_WARM), 1, 1, 1)).ambient()).isEqualTo(RoomLighting.MAX_AMBIENT);
        Lighting dark = RoomLighting.lit(USER, new RoomLight(List.of(), 0.1, 0.1, 0.1));
        assertThat(dark.lights()).allSatisfy(x -> assertThat(x.rgb()).isZero());
        assertThat(dark.ambient()).as("no lamp: an evenly lit canvas").isEqualTo(Math.min(1, USER.ambient() + USER.diffuse()));
    }

    @Test void aViewerWithOneLightShowsTheStrongestLampOnly() {
        Lighting l = RoomLighting.lit(Lighting.defaults(), new RoomLight(List.of(RIGHT_BLUE, LEFT_WARM), 0, 0, 0));
        assertThat(l.lights()).hasSize(1);
        assertThat(l.light().x()).isEqualTo(-0.6, offset(1e-12));
    }

    @Test void tinyChangesLookTheSameButAMaterialChangeDoesNot() {
        Lighting a = RoomLighting.lit(USER, new RoomLight(List.of(LEFT_WARM), 0.01, 0.01, 0.01));
        Lighting b = RoomLighting.lit(USER, new RoomLight(List.of(new RoomLight.Lamp(-0.6005, 0, 0.8, 1, 0.601, 0.3, 0.02)), 0.01, 0.01, 0.01));
        assertThat(RoomLighting.same(a, b)).isTrue();
        assertThat(RoomLighting.same(a, a.withSpecular(a.specular() + 0.1))).isFalse();
        assertThat(RoomLighting.same(a, RoomLighting.lit(USER, new RoomLight(List.of(RIGHT_BLUE), 0.01, 0.01, 0.01)))).isFalse();
    }
}
