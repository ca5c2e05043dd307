package org.treps.track;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import java.util.function.DoubleFunction;
import org.junit.jupiter.api.Test;
import org.treps.model.CameraPose;
import org.treps.model.CameraSettings;
import org.treps.track.WindowEye.Vec;

/**
 * A visitor no camera sees for a moment (a head turned away) who stopped meanwhile, on exact synthetic sightings: two
 * cameras triangulate a brisk walk across at 1.3 m/s and so learn that this face's size reads the depth 5 % long; the
 * visitor then stops within 0.45 s unseen (as in the walk-up replay rendered at 640x360, at the wall) and is seen again
 * by one camera, whose ray passes the straight-line prediction further off than the gate of a visitor seen a frame ago.
 */
class VisitorFusionGapTest {
    static final PinholeCamera A = new PinholeCamera(new CameraPose(-0.45, 0.36, 0.02, 15, -8), 70, 320, 240);
    static final PinholeCamera B = new PinholeCamera(new CameraPose(0.45, 0.36, 0.02, -15, -8), 70, 320, 240);
    static final double SPEED = 1.3, WALK_UNTIL = 1.0, STOP_AFTER = 0.45;

    /** Walks along x at 1.3 m/s for a second, then brakes evenly to a stop 0.45 s later. */
    static Vec walker(double t) {
        double x;
        if (t <= WALK_UNTIL) x = -0.7 + SPEED * t;
        else {
            double s = Math.min(t - WALK_UNTIL, STOP_AFTER);
            x = -0.7 + SPEED * WALK_UNTIL + SPEED * s - 0.5 * (SPEED / STOP_AFTER) * s * s;
        }
        return new Vec(x, 0.08, 1.5);
    }

    /** What a camera sees of {@code eye}: its exact ray and a face-size depth 5 % long. */
    static CameraView view(int camera, PinholeCamera lens, int index, double t, Vec eye) {
        PixelPoint px = lens.project(eye);
        double depth = lens.depth(eye) * 1.05;
        double fw = 40.3 / depth;
        Sighting s = new Sighting(camera, lens, lens.ray(px, false), depth, px, new Box(px.x() - fw / 2, px.y() - fw / 3, fw, fw));
        return new CameraView(camera, index, Math.round(t * 1e9), List.of(s), 1);
    }

    /** Fuses the walk seen by both cameras, then {@code after} seen by camera B alone from 1.45 s on. */
    static FusedEvent seenAgain(DoubleFunction<Vec> after) {
        VisitorFusion fusion = new VisitorFusion(CameraSettings.defaults());
        int i = 0;
        for (; i / 30.0 <= WALK_UNTIL + 1e-9; i++) {
            double t = i / 30.0;
            fusion.update(List.of(view(0, A, i, t, walker(t)), view(1, B, i, t, walker(t))));
        }
        FusedEvent e = null;
        for (double t = WALK_UNTIL + STOP_AFTER; t < WALK_UNTIL + STOP_AFTER + 0.2; t += 1 / 30.0, i++)
            e = fusion.update(view(1, B, i, t, after.apply(t)));
        return e;
    }

    @Test void aVisitorWhoStoppedWhileUnseenIsTheSameVisitorWithTheirFaceScale() {
        Vec before = walker(WALK_UNTIL), stopped = walker(WALK_UNTIL + STOP_AFTER);
        Vec extrapolated = before.plus(new Vec(SPEED * STOP_AFTER, 0, 0));
        PixelPoint px = B.project(stopped);
        assertThat(B.ray(px, false).distance(extrapolated)).as("the straight line's overshoot, off camera B's ray")
                .isGreaterThan(SightingAssociation.GATE_M);

        FusedEvent e = seenAgain(t -> stopped);
        assertThat(e.owner()).as("the owner: the visitor first seen").isEqualTo(0);
        // the face-size depth alone is 5 % long, 7.5 cm at 1.5 m; with the scale triangulation taught the eye is close
        assertThat(e.rawEye().distance(stopped)).isLessThan(0.03);
    }

    @Test void someoneElseFarFromWhereTheVisitorCouldBeIsANewVisitor() {
        // 70 cm short of the extrapolation, 11 cm behind where the visitor was last seen: walking at 1.3 m/s, no one
        // turns back that far in 0.45 s
        Vec other = walker(WALK_UNTIL).plus(new Vec(SPEED * STOP_AFTER - 0.7, 0, 0));
        FusedEvent e = seenAgain(t -> other);
        assertThat(e.owner()).isNotEqualTo(0);
    }
}
