package org.treps.track;

import static org.assertj.core.api.Assertions.assertThat;

import java.net.URISyntaxException;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.opencv.core.Mat;

/**
 * The tiled detector on a camera that sees nobody in front of busy photographs (the arc replay's centre camera, its
 * first second: the visitor is far to its left): the scan's weak candidates there are patches of the photographs,
 * and once the closer look has turned one down it is passed over for a second, so the scans after the first cost
 * few closer looks. (That a real face is still found is the room and busy replays' accuracy tests.)
 */
class TurnedDownPatchTest {
    @Test void aPatchTurnedDownIsNotLookedAtAgainEveryScan() throws URISyntaxException {
        OpenCv.load();
        Path cam0 = Path.of(TurnedDownPatchTest.class.getResource("/track/multicam_arc/truth.csv").toURI()).getParent().resolve("cam0");
        try (TiledBlazeFaceDetector detector = new TiledBlazeFaceDetector(); ImageSequenceSource src = new ImageSequenceSource(cam0, 30, false)) {
            long firstScan = 0;
            for (int i = 0; i < 30; i++) {
                Frame f = src.next();
                Mat colour = FrameProcessor.colourOf(f, false);
                assertThat(detector.detect(colour, colour)).as("frame %d: nobody in view", i).isEmpty();
                colour.release();
                f.close();
                if (i == 1) firstScan = detector.closerLooks();   // the first two frames scan all 13 regions once
            }
            long later = detector.closerLooks() - firstScan;
            // without the memory each of the 14 later full scans asks again about every patch of the first (27 then, and
            // 70 in all after it with the memory, on 2026-12-24: new weak patches come and go with the sensor noise)
            assertThat(firstScan).as("closer looks in the first full scan").isGreaterThanOrEqualTo(10);
            assertThat(later).as("closer looks in the 14 full scans after it").isLessThan(14 * firstScan / 3);
        }
    }
}
