package org.treps.track;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;
import org.treps.web.WebScene;

/** The web page measures a face's distance as the desktop tracker does: one face-box width for both. */
class WebCameraConstantsTest {
    @Test void thePageTakesTheTrackersFaceBoxWidth() {
        assertThat(WebScene.FACE_BOX_M).isEqualTo(DistanceEstimator.FACE_BOX_M);
    }
}
