package org.treps.track;

import java.util.Locale;
import java.util.stream.Collectors;

/** The CSV of {@code treps track} with several cameras: one row per fused moment, the eye in metres in the screen frame. */
public final class FusedCsv {
    public static final String HEADER = "frame,timestamp_s,detected,eye_x_m,eye_y_m,eye_z_m,cameras,triangulated,residual_m,"
            + "distance_m,face_size_distance_m,visitors,detection_ms";

    private FusedCsv() {}

    public static String row(FusedEvent e) {
        return String.format(Locale.ROOT, "%d,%.4f,%d,%.4f,%.4f,%.4f,%s,%d,%s,%.4f,%s,%d,%.2f", e.frameIndex(), e.seconds(),
                e.detected() ? 1 : 0, e.eye().x(), e.eye().y(), e.eye().z(),
                e.cameras().stream().map(String::valueOf).collect(Collectors.joining(" ")), e.triangulated() ? 1 : 0,
                Double.isNaN(e.residualM()) ? "" : String.format(Locale.ROOT, "%.4f", e.residualM()), e.distanceM(),
                Double.isNaN(e.faceSizeDistanceM()) ? "" : String.format(Locale.ROOT, "%.4f", e.faceSizeDistanceM()),
                e.visitors(), e.detectionMillis());
    }
}
