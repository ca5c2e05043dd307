package org.treps.track;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.Map;
import org.junit.jupiter.api.Test;
import org.treps.model.CameraSettings;
import org.treps.web.WebScene;

/** The web page measures a face's distance and smooths the eye and the distance as the desktop tracker does: the same constants. */
class WebCameraConstantsTest {
    @Test void thePageTakesTheTrackersFaceBoxWidth() {
        assertThat(WebScene.FACE_BOX_M).isEqualTo(DistanceEstimator.FACE_BOX_M);
    }

    @Test void thePagesOneEuroFilterTakesTheDesktopsSpeedCutoffAndDropout() {
        assertThat(WebScene.DERIVATIVE_CUTOFF_HZ).isEqualTo(OneEuroFilter.DERIVATIVE_CUTOFF_HZ);
        assertThat(WebScene.DROPOUT_SECONDS).isEqualTo(PoseSmoother.DROPOUT_SECONDS);
    }

    @Test void thePageHoldsEasesAndGlidesBackAsTheDesktopsSmootherDoes() {
        assertThat(WebScene.RECOVER_SECONDS).isEqualTo(PoseSmoother.RECOVER_SECONDS);
        CameraSettings d = CameraSettings.defaults();
        Map<String, Object> page = WebScene.camera();
        assertThat(page).containsEntry("holdSeconds", d.holdSeconds()).containsEntry("easeSeconds", d.easeSeconds())
                .containsEntry("centreX", d.centreX()).containsEntry("centreY", d.centreY())
                .containsEntry("dropoutSeconds", PoseSmoother.DROPOUT_SECONDS).containsEntry("recoverSeconds", PoseSmoother.RECOVER_SECONDS)
                .containsEntry("minCutoffHz", d.minCutoffHz()).containsEntry("beta", d.beta());
    }

    @Test void thePageSmoothsAndRestartsTheDistanceAsTheDesktopsEstimatorDoes() {
        assertThat(WebScene.DISTANCE_SMOOTHING_SECONDS).isEqualTo(DistanceEstimator.SMOOTHING_SECONDS);
        assertThat(WebScene.FACE_GONE_SECONDS).isEqualTo(FacePicker.OWNER_GONE_SECONDS);
        assertThat(WebScene.camera()).containsEntry("distanceSmoothingSeconds", DistanceEstimator.SMOOTHING_SECONDS)
                .containsEntry("faceGoneSeconds", FacePicker.OWNER_GONE_SECONDS)
                .containsEntry("distanceScale", CameraSettings.defaults().distanceScale()).containsEntry("faceBoxM", DistanceEstimator.FACE_BOX_M)
                .containsEntry("fovDegrees", CameraSettings.defaults().fovDegrees());
    }
}
