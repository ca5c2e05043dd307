package org.treps.track.roomlight;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.treps.model.RoomLight;
import org.treps.track.Frame;
import org.treps.track.FrameSource;
import org.treps.track.FrameSources;

/**
 * The smoothed estimate over replays of the Blender room, read by the real PNG-folder source at 10 frames a second:
 * a lamp switched off mid-replay has left the estimate within 1 s, and a visitor walking past a lamp neither drops
 * it nor makes its strength jump.
 */
class RoomLightReplayTest {
    static final double FPS = 10;
    @TempDir Path dir;

    /** A replay folder of the named renders, in order. */
    private Path replay(String name, List<String> frames) throws Exception {
        Path out = Files.createDirectories(dir.resolve(name));
        for (int i = 0; i < frames.size(); i++)
            Files.copy(RoomScene.DIR.resolve(frames.get(i) + ".png"), out.resolve(String.format(Locale.ROOT, "%04d.png", i)));
        return out;
    }

    private static List<String> cycle(String prefix, int variants, int count) {
        List<String> out = new ArrayList<>();
        for (int i = 0; i < count; i++) out.add(prefix + (i % variants));
        return out;
    }

    /** The estimate after every frame of the replay. */
    private static List<RoomLight> estimates(Path replay) {
        RoomLightMeter meter = new RoomLightMeter(RoomScene::camera);
        List<RoomLight> out = new ArrayList<>();
        try (FrameSource source = FrameSources.replay(replay, FPS, false)) {
            for (Frame f = source.next(); f != null; f = source.next()) {
                try (Frame frame = f) {
                    meter.accept(frame);
                    out.add(meter.latest());
                }
            }
        }
        return out;
    }

    private static RoomLight.Lamp near(RoomLight e, RoomScene.Lamp lamp, double degrees) {
        return e.lamps().stream().filter(l -> lamp.degreesTo(l) < degrees).findFirst().orElse(null);
    }

    @Test void aLampSwitchedOffLeavesTheEstimateWithinASecond() throws Exception {
        int on = 20;   // 2 s with the warm lamp on, then 2 s with it off
        List<String> frames = cycle("all_on_", 3, on);
        frames.addAll(cycle("warm_off_", 2, 20));
        List<RoomLight> e = estimates(replay("switch", frames));
        RoomScene.Lamp warm = RoomScene.lamp("warm");
        RoomLight before = e.get(on - 1);
        assertThat(before.lamps()).hasSize(3);
        assertThat(warm.degreesTo(before.lamps().get(0))).as("the warm lamp leads before it goes off").isLessThan(5);
        assertThat(warm.chromaticityErrorOf(before.lamps().get(0))).isLessThan(0.01);
        // held for a moment (a visitor could be passing), then gone for good
        assertThat(near(e.get(on + 2), warm, 5)).as("held 0.2 s after").isNotNull();
        int last = -1;
        for (int i = on; i < e.size(); i++) if (near(e.get(i), warm, 10) != null) last = i;
        double gone = (last + 1 - on) / FPS;
        assertThat(gone).as("seconds until the warm lamp left the estimate").isLessThanOrEqualTo(1.0);
        RoomLight after = e.get(e.size() - 1);
        assertThat(after.lamps()).as("the two lamps still on").hasSize(2);
        for (String name : List.of("daylight", "green")) {
            RoomScene.Lamp lamp = RoomScene.lamp(name);
            RoomLight.Lamp l = near(after, lamp, 5);
            assertThat(l).as(name).isNotNull();
            assertThat(lamp.chromaticityErrorOf(l)).as(name + " xy").isLessThan(0.01);
        }
        assertThat(after.lamps().get(0)).as("the green lamp leads now").isSameAs(near(after, RoomScene.lamp("green"), 5));
        Files.createDirectories(Path.of("target"));
        Files.writeString(Path.of("target/room-light-switch-off.txt"), String.format(Locale.ROOT,
                "warm lamp switched off at frame %d (10 fps): last in the estimate at frame %d, gone after %.1f s%n", on, last, gone));
    }

    @Test void aVisitorWalkingPastALampDoesNotFlickerIt() throws Exception {
        List<String> frames = cycle("all_on_", 3, 15);
        for (int i = 0; i < 8; i++) frames.add("visitor_" + i);
        frames.addAll(cycle("all_on_", 3, 15));
        List<RoomLight> e = estimates(replay("visitor", frames));
        RoomScene.Lamp green = RoomScene.lamp("green");
        double before = near(e.get(14), green, 5).strength();
        double low = Double.POSITIVE_INFINITY, high = 0;
        for (int i = 15; i < e.size(); i++) {
            assertThat(e.get(i).lamps()).as("frame " + i + ": the three lamps").hasSize(3);
            RoomLight.Lamp l = near(e.get(i), green, 5);
            assertThat(l).as("frame " + i + ": the green lamp, though the visitor hides it").isNotNull();
            low = Math.min(low, l.strength());
            high = Math.max(high, l.strength());
        }
        // hidden for 0.3 s, the lamp's light dips by less than a tenth and comes back
        assertThat(low / before).as("the green lamp's lowest strength, relative to before").isGreaterThan(0.9);
        assertThat(high / before).isLessThan(1.1);
        Files.writeString(Path.of("target/room-light-visitor.txt"), String.format(Locale.ROOT,
                "green lamp while a visitor walks past: strength %.3f..%.3f of before%n", low / before, high / before));
    }
}
