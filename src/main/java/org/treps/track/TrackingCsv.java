package org.treps.track;

import java.util.Locale;

/** The CSV of {@code treps track}: one row per frame. Empty cells where a frame had no face. */
public final class TrackingCsv {
    public static final String HEADER = "frame,timestamp_s,detected,face_x,face_y,face_w,face_h,raw_eye_x,raw_eye_y,"
            + "eye_x,eye_y,viewer_x,viewer_y,detection_ms,distance_m";

    private TrackingCsv() {}

    public static String row(TrackingEvent e) {
        StringBuilder sb = new StringBuilder();
        sb.append(e.frameIndex()).append(',').append(f4(e.seconds())).append(',').append(e.detected() ? 1 : 0);
        Box b = e.face();
        sb.append(',').append(b == null ? "" : f2(b.x())).append(',').append(b == null ? "" : f2(b.y()))
                .append(',').append(b == null ? "" : f2(b.width())).append(',').append(b == null ? "" : f2(b.height()));
        PixelPoint r = e.rawEye();
        sb.append(',').append(r == null ? "" : f2(r.x())).append(',').append(r == null ? "" : f2(r.y()));
        sb.append(',').append(f2(e.eye().x())).append(',').append(f2(e.eye().y()));
        sb.append(',').append(f4(e.viewerX())).append(',').append(f4(e.viewerY()));
        sb.append(',').append(f2(e.detectionMillis()));
        sb.append(',').append(Double.isNaN(e.distanceM()) ? "" : String.format(Locale.ROOT, "%.3f", e.distanceM()));
        return sb.toString();
    }

    private static String f2(double v) { return String.format(Locale.ROOT, "%.2f", v); }

    private static String f4(double v) { return String.format(Locale.ROOT, "%.4f", v); }
}
