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

    private RoomLightCsv() {}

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
