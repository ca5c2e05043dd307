package org.treps.track.roomlight;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import org.treps.model.RoomLight;

/**
 * Smooths the per-frame measurements over seconds, so that the painting's light does not flicker: each lamp is
 * followed from frame to frame by its direction; its direction, colour and strength are low-passed; a lamp that is
 * not seen is held for {@link #HOLD_SECONDS} (a visitor walking past hides it for less) and then fades out over
 * {@link #FADE_OUT_SECONDS}, so a lamp switched off has left the estimate within {@value #GONE_WITHIN} s; a new lamp
 * fades in over {@link #FADE_IN_SECONDS}. Time is the frames' own clock (a replay smooths as it was recorded).
 * Not thread-safe: one tracker thread feeds it.
 */
public final class RoomLightSmoother {
    /** A measured lamp within this angle of a followed one is the same lamp. */
    static final double MATCH_DEGREES = 8;
    /** Time constants of the direction and colour, of the strength, and of the ambient. */
    static final double DIRECTION_SECONDS = 1.0, STRENGTH_SECONDS = 1.5, AMBIENT_SECONDS = 2.0;
    static final double HOLD_SECONDS = 0.4, FADE_OUT_SECONDS = 0.4, FADE_IN_SECONDS = 1.0;
    /** A lamp switched off has left the estimate this long after its last frame, at most. */
    public static final double GONE_WITHIN = HOLD_SECONDS + FADE_OUT_SECONDS;

    private final List<Followed> lamps = new ArrayList<>();
    private double ar, ag, ab;
    private double last = Double.NaN;

    /** Takes one frame's measurement at {@code seconds} on the source's clock and returns the smoothed estimate. */
    public RoomLight update(RoomLight measured, double seconds) {
        boolean first = Double.isNaN(last);
        double dt = first ? 0 : Math.max(0, seconds - last);
        last = seconds;
        double aDir = blend(dt, DIRECTION_SECONDS), aStrength = blend(dt, STRENGTH_SECONDS), aAmbient = blend(dt, AMBIENT_SECONDS);
        if (first) {
            ar = measured.ambientRed();
            ag = measured.ambientGreen();
            ab = measured.ambientBlue();
        } else {
            ar += aAmbient * (measured.ambientRed() - ar);
            ag += aAmbient * (measured.ambientGreen() - ag);
            ab += aAmbient * (measured.ambientBlue() - ab);
        }
        List<Followed> unmatched = new ArrayList<>(lamps);
        for (RoomLight.Lamp m : measured.lamps()) {   // strongest first: a strong lamp claims its follower before a weak neighbour
            Followed best = null;
            double bestAngle = MATCH_DEGREES;
            for (Followed f : unmatched) {
                double a = f.lamp.degreesTo(m);
                if (a <= bestAngle) {
                    best = f;
                    bestAngle = a;
                }
            }
            if (best == null) {
                // on the very first frame there is no history to be smooth against: the room as it is
                lamps.add(new Followed(m, seconds, first ? 1 : 0));
            } else {
                unmatched.remove(best);
                best.take(m, seconds, aDir, aStrength);
            }
        }
        for (Followed f : lamps) {
            boolean seen = seconds - f.lastSeen <= HOLD_SECONDS;
            f.presence = seen ? Math.min(1, f.presence + dt / FADE_IN_SECONDS) : Math.max(0, f.presence - dt / FADE_OUT_SECONDS);
        }
        lamps.removeIf(f -> f.presence <= 0 && seconds - f.lastSeen > HOLD_SECONDS);
        List<RoomLight.Lamp> out = new ArrayList<>();
        lamps.stream().filter(f -> f.presence > 0).sorted(Comparator.comparingDouble(Followed::shown).reversed())
                .forEach(f -> out.add(f.lamp.withStrength(f.shown())));
        return new RoomLight(out, ar, ag, ab);
    }

    /** The share of a step of {@code dt} seconds a first-order low-pass of time constant {@code tau} takes. */
    private static double blend(double dt, double tau) { return 1 - Math.exp(-dt / tau); }

    private static final class Followed {
        RoomLight.Lamp lamp;
        double lastSeen, presence;

        Followed(RoomLight.Lamp lamp, double seen, double presence) {
            this.lamp = lamp;
            this.lastSeen = seen;
            this.presence = presence;
        }

        double shown() { return lamp.strength() * presence; }

        void take(RoomLight.Lamp m, double seconds, double aDir, double aStrength) {
            RoomLight.Lamp l = lamp;
            // a unit vector low-passed component-wise and renormalised: fine for the few degrees a lamp moves by
            lamp = new RoomLight.Lamp(l.x() + aDir * (m.x() - l.x()), l.y() + aDir * (m.y() - l.y()), l.z() + aDir * (m.z() - l.z()),
                    l.red() + aDir * (m.red() - l.red()), l.green() + aDir * (m.green() - l.green()), l.blue() + aDir * (m.blue() - l.blue()),
                    l.strength() + aStrength * (m.strength() - l.strength()));
            lastSeen = seconds;
        }
    }
}
