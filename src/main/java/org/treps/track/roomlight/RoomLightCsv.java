package org.treps.track.roomlight;

import java.util.Locale;
import org.treps.model.RoomLight;

/**
 * The CSV of {@code treps track --room-light-csv}: one row per frame, the frame index, then for each of the
 * {@link RoomLight#MAX_LAMPS} light slots, strongest first, the direction (screen frame: x right, y up, z into the
 * room), the linear colour and the strength (empty cells for a slot without a lamp), then the ambient's linear r, g, b.
 */
public final class RoomLightCsv {
    public static final String HEADER;
    static {
        StringBuilder sb = new StringBuilder("frame");
        for (int i = 1; i <= RoomLight.MAX_LAMPS; i++)
            for (String c : new String[] {"x", "y", "z", "r", "g", "b", "strength"}) sb.append(",light").append(i).append('_').append(c);
        HEADER = sb.append(",ambient_r,ambient_g,ambient_b").toString();
    }

    /**
     * The CSV of a rig ({@code treps track} with several cameras): {@link #HEADER}'s columns, then for each light slot
     * the cameras that saw that lamp in the newest measurement (their indices in the settings file's order, space
     * separated; empty for a lamp held from earlier ones) and its distance from the canvas centre in metres where
     * their rays were triangulated (empty where its direction is the views' mean).
     */
    public static final String RIG_HEADER;
    static {
        StringBuilder sb = new StringBuilder(HEADER);
        for (int i = 1; i <= RoomLight.MAX_LAMPS; i++) sb.append(",light").append(i).append("_cameras,light").append(i).append("_distance_m");
        RIG_HEADER = sb.toString();
    }

    private RoomLightCsv() {}

    /**
     * A row of {@link #RIG_HEADER}: the smoothed {@code estimate}, each of its lamps matched to the nearest lamp of
     * {@code measured} (what it was smoothed from) within the smoother's same-lamp angle for the added columns.
     */
    public static String rigRow(int frame, RoomLight estimate, RoomLightMerge.Merged measured) {
        StringBuilder sb = new StringBuilder(row(frame, estimate));
        for (int i = 0; i < RoomLight.MAX_LAMPS; i++) {
            RoomLightMerge.MergedLamp m = i < estimate.lamps().size() ? nearest(estimate.lamps().get(i), measured) : null;
            if (m == null) {
                sb.append(",,");
                continue;
            }
            sb.append(',');
            for (int k = 0; k < m.cameras().size(); k++) sb.append(k == 0 ? "" : " ").append(m.cameras().get(k));
            sb.append(',').append(m.triangulated() ? f(m.distanceM(), 4) : "");
        }
        return sb.toString();
    }

    private static RoomLightMerge.MergedLamp nearest(RoomLight.Lamp lamp, RoomLightMerge.Merged measured) {
        RoomLightMerge.MergedLamp best = null;
        double bestAngle = RoomLightSmoother.MATCH_DEGREES;
        for (RoomLightMerge.MergedLamp m : measured.lamps()) {
            double a = lamp.degreesTo(m.lamp());
            if (a <= bestAngle) {
                best = m;
                bestAngle = a;
            }
        }
        return best;
    }

    public static String row(int frame, RoomLight e) {
        StringBuilder sb = new StringBuilder().append(frame);
        for (int i = 0; i < RoomLight.MAX_LAMPS; i++) {
            if (i < e.lamps().size()) {
                RoomLight.Lamp l = e.lamps().get(i);
                for (double v : new double[] {l.x(), l.y(), l.z(), l.red(), l.green(), l.blue()}) sb.append(',').append(f(v, 4));
                sb.append(',').append(f(l.strength(), 6));
            } else {
                sb.append(",".repeat(7));
            }
        }
        return sb.append(',').append(f(e.ambientRed(), 5)).append(',').append(f(e.ambientGreen(), 5)).append(',')
                .append(f(e.ambientBlue(), 5)).toString();
    }

    private static String f(double v, int digits) { return String.format(Locale.ROOT, "%." + digits + "f", v); }
}
