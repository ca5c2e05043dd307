package org.treps.track.roomlight;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.opencv.core.CvType;
import org.opencv.core.Mat;
import org.opencv.imgproc.Imgproc;
import org.treps.model.CameraPose;
import org.treps.model.CameraSettings;
import org.treps.model.RoomLight;
import org.treps.track.OpenCv;

/**
 * One frame's room light, unsmoothed (docs/room-light.md, docs/decisions/room-light-from-bright-regions.md): the
 * bright regions of the frame are the lamps and windows; each one's direction comes from its centre through the
 * camera's field of view and position, its colour from the unsaturated halo around it, its strength from the light
 * in it and its halo; the rest of the frame is the ambient. Stateless and thread-safe.
 */
public final class RoomLightEstimator {
    /** A channel at or above this 8-bit level is clipped: its colour is lost. */
    static final int SATURATED = 250;
    /** A region is bright from this linear luminance (sRGB 188), or 10 times the frame's mean if that is more. */
    static final double MIN_THRESHOLD = 0.5, MEAN_FACTOR = 10, MAX_THRESHOLD = 0.95;
    /** Smaller regions are noise or a spark, not a light (pixels at 320 px wide). */
    static final int MIN_AREA = 3;
    /**
     * A region with less than this share of the strongest one's strength is not a dominant light: a patch of ceiling
     * the lamp below lights, a reflection in a glass case (in the test room, 2 % of the strongest lamp).
     */
    static final double MIN_SHARE = 0.05;
    /** The halo a region's colour and strength are read in, and the ring beyond it that is its background (pixels at 320 px wide). */
    static final double HALO_PX = 6, BACKGROUND_PX = 12;
    /**
     * How far a lamp is taken to be from the camera, to move its direction from the camera to the canvas centre. The
     * camera cannot see depth; 3 m is a gallery's ceiling lamp. With the default camera 0.17 m above the screen centre
     * the correction is at most 3 degrees, and an error of a metre in this distance changes it by under one.
     */
    public static final double LAMP_DISTANCE_M = 3.0;

    private static final float[] LINEAR = new float[256];
    static {
        for (int i = 0; i < 256; i++) {
            double c = i / 255.0;   // the sRGB transfer curve, inverted: webcams deliver sRGB
            LINEAR[i] = (float) (c <= 0.04045 ? c / 12.92 : Math.pow((c + 0.055) / 1.055, 2.4));
        }
    }

    private RoomLightEstimator() {}

    /** The linear value of an 8-bit sRGB level. */
    public static double linear(int level) { return LINEAR[level & 0xFF]; }

    /**
     * Measures {@code image} (8-bit BGR, BGRA or grey, in camera orientation: not mirrored; not modified) as seen
     * by the camera {@code settings} describe (its horizontal field of view and its position in the screen frame).
     */
    public static RoomLight measure(Mat image, CameraSettings settings) {
        // one camera looks straight out (its yaw and pitch are a rig's, docs/head-tracking.md): as before rigs
        return measure(image, settings.fovDegrees(), CameraPose.at(settings.cameraXM(), settings.cameraYM(), settings.cameraZM()));
    }

    /**
     * Measures {@code image} as seen by a camera of the horizontal field of view {@code fovDegrees} at {@code pose}
     * (one camera of a rig): each lamp's ray is turned into the screen frame by the pose's yaw and pitch, as
     * {@code org.treps.track.PinholeCamera} turns a pixel into a ray. A pose looking straight out is the camera of
     * {@link #measure(Mat, CameraSettings)}, to the bit.
     */
    public static RoomLight measure(Mat image, double fovDegrees, CameraPose pose) {
        OpenCv.load();
        int w = image.cols(), h = image.rows(), ch = image.channels();
        if (image.depth() != CvType.CV_8U || !(ch == 1 || ch == 3 || ch == 4))
            throw new IllegalArgumentException("need an 8-bit grey, BGR or BGRA frame, got type " + CvType.typeToString(image.type()));
        Mat src = image.isContinuous() ? image : image.clone();
        byte[] px = new byte[w * h * ch];
        src.get(0, 0, px);
        if (src != image) src.release();
        Pixels p = Pixels.of(px, w, h, ch);
        double threshold = Math.min(MAX_THRESHOLD, Math.max(MIN_THRESHOLD, MEAN_FACTOR * p.meanLuminance()));
        byte[] mask = new byte[w * h], open = new byte[w * h];
        for (int i = 0; i < mask.length; i++) {
            boolean bright = p.y[i] >= threshold || p.saturated[i];
            mask[i] = (byte) (bright ? 255 : 0);
            open[i] = (byte) (bright ? 0 : 255);
        }
        Regions regions = Regions.of(mask, open, w, h);
        double scale = w / 320.0;
        return measure(p, regions, HALO_PX * scale, BACKGROUND_PX * scale, fovDegrees, pose);
    }

    private static RoomLight measure(Pixels p, Regions r, double halo, double background, double fovDegrees, CameraPose s) {
        int n = r.count;
        // the ring beyond each halo is its background: the wall the lamp hangs on, lit and tinted by the room
        float[][] bg = new float[n][];
        List<List<float[]>> samples = new ArrayList<>();
        for (int k = 0; k < n; k++) samples.add(new ArrayList<>());
        for (int i = 0; i < p.y.length; i++) {
            int k = r.owner[i];
            if (k > 0 && r.distance[i] > halo && r.distance[i] <= background && !p.saturated[i])
                samples.get(k).add(new float[] {p.r[i], p.g[i], p.b[i], p.y[i]});
        }
        for (int k = 1; k < n; k++) bg[k] = median(samples.get(k));
        double f = (p.w / 2.0) / Math.tan(Math.toRadians(fovDegrees) / 2);
        double[] sumY = new double[n], sumU = new double[n], sumV = new double[n], strength = new double[n];
        double[][] colour = new double[n][3];
        double ar = 0, ag = 0, ab = 0;
        int ambientCount = 0;
        for (int i = 0; i < p.y.length; i++) {
            int k = r.owner[i];
            double d = r.distance[i];
            if (k <= 0 || d > background || r.area[k] < MIN_AREA) {
                ar += p.r[i];
                ag += p.g[i];
                ab += p.b[i];
                ambientCount++;
                continue;
            }
            if (d > halo) continue;
            int u = i % p.w, v = i / p.w;
            double du = u + 0.5 - p.w / 2.0, dv = v + 0.5 - p.h / 2.0;
            if (d == 0) {   // the region itself: its centre, weighted by light (a clipped core weighs alike)
                sumY[k] += p.y[i];
                sumU[k] += p.y[i] * du;
                sumV[k] += p.y[i] * dv;
            }
            // each pixel's share of the sky: 1/f^2 on the axis, cos^3 off it
            double cos = 1 / Math.sqrt(1 + (du * du + dv * dv) / (f * f));
            double extra = p.y[i] - (bg[k] == null ? 0 : bg[k][3]);
            if (extra > 0) strength[k] += extra * cos * cos * cos / (f * f);
            if (!p.saturated[i] && bg[k] != null) {
                colour[k][0] += Math.max(0, p.r[i] - bg[k][0]);
                colour[k][1] += Math.max(0, p.g[i] - bg[k][1]);
                colour[k][2] += Math.max(0, p.b[i] - bg[k][2]);
            } else if (!p.saturated[i]) {
                colour[k][0] += p.r[i];
                colour[k][1] += p.g[i];
                colour[k][2] += p.b[i];
            }
        }
        List<RoomLight.Lamp> lamps = new ArrayList<>();
        for (int k = 1; k < n; k++) {
            if (r.area[k] < MIN_AREA || !(sumY[k] > 0) || !(strength[k] > 0)) continue;
            double[] dir = direction(sumU[k] / sumY[k], sumV[k] / sumY[k], f, s);
            double[] c = colour[k];
            double max = Math.max(c[0], Math.max(c[1], c[2]));
            lamps.add(max > 0 ? new RoomLight.Lamp(dir[0], dir[1], dir[2], c[0] / max, c[1] / max, c[2] / max, strength[k])
                    : new RoomLight.Lamp(dir[0], dir[1], dir[2], 1, 1, 1, strength[k]));   // no unclipped pixel: white
        }
        double strongest = lamps.stream().mapToDouble(RoomLight.Lamp::strength).max().orElse(0);
        lamps.removeIf(l -> l.strength() < MIN_SHARE * strongest);
        int m = Math.max(1, ambientCount);
        return new RoomLight(lamps, ar / m, ag / m, ab / m);
    }

    /**
     * The direction from the canvas centre (screen frame, unit) of a lamp seen {@code du}, {@code dv} pixels right of
     * and below the image's centre by a camera of focal length {@code f} pixels at {@code pose}: the lamp is taken
     * {@link #LAMP_DISTANCE_M} from the camera along the pixel's ray. {@link #pixelOf} is its inverse.
     */
    static double[] direction(double du, double dv, double f, CameraPose pose) {
        // the camera looks into the room (+z) with its up along +y, so the image's right is the screen's -x
        double[] ray = turned(unit(-du / f, -dv / f, 1), pose);
        return unit(pose.xM() + LAMP_DISTANCE_M * ray[0], pose.yM() + LAMP_DISTANCE_M * ray[1],
                pose.zM() + LAMP_DISTANCE_M * ray[2]);
    }

    /**
     * Where the camera {@code s} describes sees {@code lamp}, looking straight out as {@link #measure(Mat, CameraSettings)}
     * takes it: {@link #pixelOf(RoomLight.Lamp, double, CameraPose, int, int)} at that pose.
     */
    public static double[] pixelOf(RoomLight.Lamp lamp, CameraSettings s, int width, int height) {
        return pixelOf(lamp, s.fovDegrees(), CameraPose.at(s.cameraXM(), s.cameraYM(), s.cameraZM()), width, height);
    }

    /**
     * Where a camera of the horizontal field of view {@code fovDegrees} at {@code pose} sees {@code lamp}: the exact
     * inverse of {@link #measure(Mat, double, CameraPose)}'s direction (the lamp {@link #LAMP_DISTANCE_M} from the
     * camera, the pose's yaw and pitch undone), as x, y in pixels of a {@code width} x {@code height} frame in camera
     * orientation (not mirrored); null where that camera cannot see it: behind it or outside its frame. For drawing
     * the estimate on the frame.
     */
    public static double[] pixelOf(RoomLight.Lamp lamp, double fovDegrees, CameraPose pose, int width, int height) {
        double[] ray = unturned(fromCamera(lamp, pose), pose);
        if (!(ray[2] > 1e-9)) return null;
        double f = (width / 2.0) / Math.tan(Math.toRadians(fovDegrees) / 2);
        double x = width / 2.0 - f * ray[0] / ray[2], y = height / 2.0 - f * ray[1] / ray[2];
        return x >= 0 && x <= width && y >= 0 && y <= height ? new double[] {x, y} : null;
    }

    /**
     * The ray from the camera at {@code pose} on which {@link #measure(Mat, double, CameraPose)} saw {@code lamp}, in
     * the screen frame, {@link #LAMP_DISTANCE_M} long: from the camera's position to the point along the lamp's
     * direction from the canvas centre that lies that far from the camera (the measurement's depth guess, undone).
     * What two cameras' views of one lamp are triangulated from ({@link RoomLightMerge}).
     */
    static double[] fromCamera(RoomLight.Lamp lamp, CameraPose pose) {
        double cx = pose.xM(), cy = pose.yM(), cz = pose.zM();
        double dc = lamp.x() * cx + lamp.y() * cy + lamp.z() * cz, c2 = cx * cx + cy * cy + cz * cz;
        double t = dc + Math.sqrt(Math.max(0, dc * dc - c2 + LAMP_DISTANCE_M * LAMP_DISTANCE_M));
        return new double[] {t * lamp.x() - cx, t * lamp.y() - cy, t * lamp.z() - cz};
    }

    /**
     * A ray in the camera's frame (x its image's left, y its up, z its axis) in the screen frame: yaw turns the axis
     * about the vertical towards +x, pitch tips it up, the image's horizontal stays level (PinholeCamera's axes:
     * its right is -x here, its down -y). Straight out it is the ray itself, untouched.
     */
    private static double[] turned(double[] c, CameraPose pose) {
        if (pose.yawDegrees() == 0 && pose.pitchDegrees() == 0) return c;
        double[][] axes = axes(pose);
        double[] w = new double[3];
        for (int i = 0; i < 3; i++) w[i] = c[0] * axes[0][i] + c[1] * axes[1][i] + c[2] * axes[2][i];
        return w;
    }

    /** {@link #turned}'s inverse: a screen-frame ray in the camera's frame (the axes are orthonormal: the transpose). */
    private static double[] unturned(double[] w, CameraPose pose) {
        if (pose.yawDegrees() == 0 && pose.pitchDegrees() == 0) return w;
        double[][] axes = axes(pose);
        double[] c = new double[3];
        for (int k = 0; k < 3; k++) c[k] = w[0] * axes[k][0] + w[1] * axes[k][1] + w[2] * axes[k][2];
        return c;
    }

    /** The camera's left (-right), up (-down) and forward axes in the screen frame. */
    private static double[][] axes(CameraPose pose) {
        double yaw = Math.toRadians(pose.yawDegrees()), pitch = Math.toRadians(pose.pitchDegrees());
        double sy = Math.sin(yaw), cy = Math.cos(yaw), sp = Math.sin(pitch), cp = Math.cos(pitch);
        return new double[][] {{cy, 0, -sy}, {-sp * sy, cp, -sp * cy}, {sy * cp, sp, cy * cp}};
    }

    private static double[] unit(double x, double y, double z) {
        double len = Math.sqrt(x * x + y * y + z * z);
        return new double[] {x / len, y / len, z / len};
    }

    /** Per-channel medians (r, g, b, luminance) of {@code samples}, or null when there are none. */
    private static float[] median(List<float[]> samples) {
        if (samples.isEmpty()) return null;
        float[] out = new float[4];
        float[] column = new float[samples.size()];
        for (int c = 0; c < 4; c++) {
            for (int i = 0; i < column.length; i++) column[i] = samples.get(i)[c];
            Arrays.sort(column);
            out[c] = column[column.length / 2];
        }
        return out;
    }

    /** A frame in linear light: channels, luminance and where any channel clipped. */
    private record Pixels(int w, int h, float[] r, float[] g, float[] b, float[] y, boolean[] saturated) {
        static Pixels of(byte[] px, int w, int h, int ch) {
            int n = w * h;
            float[] r = new float[n], g = new float[n], b = new float[n], y = new float[n];
            boolean[] sat = new boolean[n];
            for (int i = 0; i < n; i++) {
                int bi, gi, ri;
                if (ch == 1) {
                    bi = gi = ri = px[i] & 0xFF;
                } else {
                    bi = px[ch * i] & 0xFF;
                    gi = px[ch * i + 1] & 0xFF;
                    ri = px[ch * i + 2] & 0xFF;
                }
                r[i] = LINEAR[ri];
                g[i] = LINEAR[gi];
                b[i] = LINEAR[bi];
                y[i] = (float) RoomLight.luminance(r[i], g[i], b[i]);
                sat[i] = ri >= SATURATED || gi >= SATURATED || bi >= SATURATED;
            }
            return new Pixels(w, h, r, g, b, y, sat);
        }

        double meanLuminance() {
            double sum = 0;
            for (float v : y) sum += v;
            return sum / y.length;
        }
    }

    /**
     * The bright regions (8-connected) and, for every pixel, the region nearest to it and how far away (0 inside
     * one). Region 0 is none; {@code area[k]} is region k's size in pixels.
     */
    private record Regions(int count, int[] area, int[] owner, float[] distance) {
        static Regions of(byte[] mask, byte[] open, int w, int h) {
            Mat m = new Mat(h, w, CvType.CV_8U), o = new Mat(h, w, CvType.CV_8U);
            Mat labels = new Mat(), stats = new Mat(), centroids = new Mat(), dist = new Mat(), near = new Mat();
            try {
                m.put(0, 0, mask);
                o.put(0, 0, open);
                int count = Imgproc.connectedComponentsWithStats(m, labels, stats, centroids, 8, CvType.CV_32S);
                int[] area = new int[count];
                for (int k = 1; k < count; k++) area[k] = (int) stats.get(k, Imgproc.CC_STAT_AREA)[0];
                int[] label = new int[w * h];
                labels.get(0, 0, label);
                int[] owner = new int[w * h];
                float[] distance = new float[w * h];
                if (count > 1) {
                    // the distance from every other pixel to the nearest bright pixel, and which bright patch that is
                    Imgproc.distanceTransformWithLabels(o, dist, near, Imgproc.DIST_L2, Imgproc.DIST_MASK_5, Imgproc.DIST_LABEL_CCOMP);
                    int[] patch = new int[w * h];
                    near.get(0, 0, patch);
                    dist.get(0, 0, distance);
                    // the transform numbers the bright patches its own way: map them to the component labels through their pixels
                    int maxPatch = 0;
                    for (int v : patch) maxPatch = Math.max(maxPatch, v);
                    int[] toRegion = new int[maxPatch + 1];
                    for (int i = 0; i < label.length; i++) if (label[i] > 0) toRegion[patch[i]] = label[i];
                    for (int i = 0; i < owner.length; i++) owner[i] = label[i] > 0 ? label[i] : toRegion[patch[i]];
                } else {
                    Arrays.fill(distance, Float.POSITIVE_INFINITY);
                }
                return new Regions(count, area, owner, distance);
            } finally {
                m.release();
                o.release();
                labels.release();
                stats.release();
                centroids.release();
                dist.release();
                near.release();
            }
        }
    }
}
