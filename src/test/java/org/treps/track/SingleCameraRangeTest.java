package org.treps.track;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.treps.model.CameraPose;
import org.treps.model.CameraSettings;
import org.treps.track.WindowEye.Vec;

/**
 * One camera carrying on a visitor two cameras had triangulated, on synthetic sightings (exact rays, no detector): the
 * face-size range of a 20 px face wobbles by about 5 % a frame (a pixel of its width), and the range filter must trust
 * it only that much. The earlier fixed-gain filter let such frames (and their rate) walk the eye 10 cm off in a
 * quarter of a second on the arc replay.
 */
class SingleCameraRangeTest {
    static final PinholeCamera A = new PinholeCamera(new CameraPose(-0.45, 0.36, 0.02, 15, -8), 70, 320, 240);
    static final PinholeCamera B = new PinholeCamera(new CameraPose(0.45, 0.36, 0.02, -15, -8), 70, 320, 240);

    /** Walking across at 2 m from the screen, 0.4 m/s. */
    static Vec eyeAt(double t) { return new Vec(-0.4 + 0.4 * t, 0.08, 2.0); }

    /** The eye's exact ray and a face-size depth {@code noise} times off; the face's width as a 63 mm spacing has it there. */
    static Sighting sighting(int camera, PinholeCamera lens, double t, double noise) {
        Vec eye = eyeAt(t);
        PixelPoint px = lens.project(eye);
        double fw = 40.3 / lens.depth(eye);
        return new Sighting(camera, lens, lens.ray(px, false), lens.depth(eye) * noise, px, new Box(px.x() - fw / 2, px.y() - fw / 3, fw, fw));
    }

    static CameraView view(int camera, int index, double t, Sighting s) {
        return new CameraView(camera, index, Math.round(t * 1e9), List.of(s), 1);
    }

    @Test void aSmallFacesNoisySizeMovesACarriedRangeLittle() {
        VisitorFusion fusion = new VisitorFusion(CameraSettings.defaults());
        Random random = new Random(24);
        double squares = 0, faceSquares = 0, beforeBlink = Double.NaN, afterBlink = 0;
        int frames = 0;
        for (int i = 0; i < 60; i++) {
            double t = i / 30.0;
            // the second's noise: 5 % a frame (a 20 px face's pixel), and one frame 16 % long (a blink, a half-cut box)
            double noise = i == 36 ? 1.16 : 1 + 0.05 * random.nextGaussian();
            FusedEvent e = fusion.update(view(0, i, t, sighting(0, A, t, noise)));
            if (i < 30) {
                e = fusion.update(view(1, i, t, sighting(1, B, t, 1 + 0.05 * random.nextGaussian())));
                assertThat(e.triangulated()).isTrue();
                continue;
            }
            // camera B lost the visitor (its last view goes stale within two frames): camera A alone, its face 20 px wide
            if (!e.cameras().equals(List.of(0))) continue;
            double err = e.rawEye().distance(eyeAt(t));
            Vec faceSized = A.atDepth(A.ray(A.project(eyeAt(t)), false), A.depth(eyeAt(t)) * noise);
            squares += err * err;
            faceSquares += Math.pow(faceSized.distance(eyeAt(t)), 2);
            if (i == 35) beforeBlink = err;
            if (i >= 36 && i < 40) afterBlink = Math.max(afterBlink, err);
            frames++;
        }
        assertThat(frames).isGreaterThanOrEqualTo(28);
        double rms = Math.sqrt(squares / frames), faceRms = Math.sqrt(faceSquares / frames);
        // the 16 % frame is 32 cm long at 2 m: it may move the eye a few centimetres, not 10 (the fixed gain's rate did)
        assertThat(afterBlink - beforeBlink).as("what the long frame added to the error, m").isLessThan(0.04);
        // over the second alone the eye is much nearer the truth than the frames' face sizes put it
        assertThat(rms).as("RMS error of the carried eye, m (face size alone: %.3f m)", faceRms).isLessThan(faceRms / 2);
    }

    /**
     * Two cameras triangulate a visitor whose face size reads 7 % long in every camera (a smaller face than the
     * population's); then a third camera, which never saw the visitor with another, carries them on alone: the scale
     * the first two taught belongs to the face, so the third camera's range is right too, not 7 % long.
     */
    @Test void theFaceScaleTwoCamerasLearntCarriesToAThird() {
        PinholeCamera c = new PinholeCamera(new CameraPose(0, 0.36, 0.02, 0, -8), 60, 320, 240);
        VisitorFusion fusion = new VisitorFusion(CameraSettings.defaults());
        Random random = new Random(24);
        double error = 0, faceError = 0;
        int frames = 0;
        for (int i = 0; i < 60; i++) {
            double t = i / 30.0;
            double noise = 1.07 * (1 + 0.03 * random.nextGaussian());
            if (i < 20) {
                fusion.update(view(0, i, t, sighting(0, A, t, noise)));
                FusedEvent e = fusion.update(view(1, i, t, sighting(1, B, t, 1.07 * (1 + 0.03 * random.nextGaussian()))));
                assertThat(e.triangulated()).isTrue();
                continue;
            }
            FusedEvent e = fusion.update(view(2, i, t, sighting(2, c, t, noise)));
            if (!e.cameras().equals(List.of(2))) continue;
            double truth = c.origin().distance(eyeAt(t));
            error += Math.abs(e.rawEye().distance(c.origin()) - truth) / truth;
            faceError += Math.abs(noise - 1);
            frames++;
        }
        assertThat(frames).isGreaterThanOrEqualTo(35);
        assertThat(faceError / frames).as("the face size's own mean error").isGreaterThan(0.05);
        assertThat(error / frames).as("mean range error of the third camera, carried scale").isLessThan(0.02);
    }
}
