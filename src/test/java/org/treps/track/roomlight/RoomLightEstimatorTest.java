package org.treps.track.roomlight;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.junit.jupiter.api.Test;
import org.opencv.core.Mat;
import org.treps.model.RoomLight;

/**
 * One frame at a time, unsmoothed, on Cycles renders of a room with three emissive lamps whose cores saturate
 * (src/test/resources/roomlight/make_room.py): every lamp found in its direction within 5 degrees and its CIE xy
 * within 0.01, ranked by strength (the strongest first). Writes the measured figures to target/room-light-accuracy.md.
 */
class RoomLightEstimatorTest {
    @Test void everyLampIsFoundInItsDirectionAndColourStrongestFirst() throws Exception {
        List<RoomScene.Lamp> truth = RoomScene.lamps();
        RoomScene.Lamp strongest = truth.stream().max(java.util.Comparator.comparingDouble(RoomScene.Lamp::strength)).orElseThrow();
        List<String> rows = new ArrayList<>();
        for (String name : List.of("all_on_0", "all_on_1", "all_on_2")) {
            Mat frame = RoomScene.frame(name);
            RoomLight e = RoomLightEstimator.measure(frame, RoomScene.camera());
            frame.release();
            assertThat(e.lamps()).as(name + ": one light per lamp").hasSize(truth.size());
            for (RoomScene.Lamp lamp : truth) {
                RoomLight.Lamp found = nearest(e, lamp);
                double deg = lamp.degreesTo(found), dxy = lamp.chromaticityErrorOf(found);
                rows.add(String.format(Locale.ROOT, "| %s | %s | %.2f | %.4f | %d |", name, lamp.name(), deg, dxy, e.lamps().indexOf(found) + 1));
                assertThat(deg).as(name + ", " + lamp.name() + ": degrees off").isLessThan(5);
                assertThat(dxy).as(name + ", " + lamp.name() + ": xy off").isLessThan(0.01);
            }
            assertThat(nearest(e, strongest)).as(name + ": the strongest lamp first").isSameAs(e.lamps().get(0));
            // and the rest in their order too: the green lamp is nearer and outshines the larger daylight one
            List<RoomLight.Lamp> byTruth = truth.stream().sorted(java.util.Comparator.comparingDouble(RoomScene.Lamp::strength).reversed())
                    .map(l -> nearest(e, l)).toList();
            assertThat(byTruth).as(name + ": ranked as the lamps' luminance times solid angle").isEqualTo(e.lamps());
        }
        // what a frame costs the tracker's thread (a kiosk measures every frame while its room light is on)
        Mat frame = RoomScene.frame("all_on_0");
        for (int i = 0; i < 10; i++) RoomLightEstimator.measure(frame, RoomScene.camera());
        long start = System.nanoTime();
        for (int i = 0; i < 40; i++) RoomLightEstimator.measure(frame, RoomScene.camera());
        double ms = (System.nanoTime() - start) / 40 / 1e6;
        frame.release();
        rows.add(String.format(Locale.ROOT, "%nmeasuring one 320x240 frame: %.2f ms", ms));
        Files.createDirectories(Path.of("target"));
        Files.writeString(Path.of("target/room-light-accuracy.md"), "| frame | lamp | direction error ° | xy error | rank |\n|---|---|---|---|---|\n"
                + String.join("\n", rows) + "\n");
    }

    static RoomLight.Lamp nearest(RoomLight e, RoomScene.Lamp lamp) {
        return e.lamps().stream().min(java.util.Comparator.comparingDouble(lamp::degreesTo)).orElseThrow();
    }
}
