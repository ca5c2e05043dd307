package org.treps.track;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import org.opencv.core.Mat;

/**
 * Short-range BlazeFace made to see across a room. At 320x240 the network, seeing the whole frame at 128x128,
 * finds faces of about 41 px and up; a visitor 2-4 m away is 18-30 px. So the frame is also searched in
 * overlapping square tiles of {@link #TILE} frame widths (at 320x240: 12 tiles of 120 px, 4 across and 3 down, at
 * least {@link #OVERLAP} widths, 40 px, overlapping each neighbour), each enlarged to the network's input (an 18 px
 * face becomes 15% of the tile, within the model's smallest anchor), and each face already found is followed by a look at a square of
 * {@link #FOLLOW_WIDTHS} face widths around where it was (a 2x-and-more local search: small faces get 40+ px and
 * steady eye keypoints). The tiles are too many to search every frame: following costs the local looks plus one
 * step of the scan (the whole frame or one tile, in turn); with nothing to follow, {@link #ACQUIRE_STEPS} steps a
 * frame cover the 13 steps (the frame and 12 tiles) in two frames. Measured against the full-range model in docs/head-tracking.md.
 * Not thread-safe (it remembers the last frame's faces).
 */
public final class TiledBlazeFaceDetector implements FaceDetector {
    /** A followed face is looked for in a square this many of its widths across. */
    static final double FOLLOW_WIDTHS = 3.0;
    /** Tile side as a fraction of the frame width: 120 px at 320x240. */
    static final double TILE = 0.375;
    /** Tiles overlap by at least this fraction of the frame width, so every face the whole-frame look misses fits one. */
    static final double OVERLAP = 0.125;
    /** Scan steps per frame with nothing to follow. */
    static final int ACQUIRE_STEPS = 7;
    /** At most this many faces are followed (a crowd: the owner and the largest others). */
    static final int MAX_FOLLOWED = 4;
    private static final double SAME_FACE_IOU = 0.3;
    /** A scan keeps candidates this weak; each is then confirmed (score 0.5) by a closer look, which kills the wall's false faces. */
    static final double SCAN_SCORE = 0.15;
    /** The smallest local look, in frame pixels. */
    static final double MIN_LOOK = 48;

    private final BlazeFaceDetector net = new BlazeFaceDetector(BlazeFaceDetector.Model.SHORT_RANGE);
    private List<Box> followed = List.of();
    private int scanStep;
    private int lastWidth, lastHeight;

    @Override public List<FaceCandidate> detect(Mat colour, Mat prepared) {
        int w = colour.cols(), h = colour.rows();
        if (w != lastWidth || h != lastHeight) {
            followed = List.of();
            scanStep = 0;
            lastWidth = w;
            lastHeight = h;
        }
        List<FaceCandidate> found = new ArrayList<>();
        for (Box b : followed) {
            FaceCandidate f = closer(colour, b);
            if (f != null) addNew(found, f);
        }
        List<int[]> scan = scan(w, h);
        int steps = followed.isEmpty() ? ACQUIRE_STEPS : 1;
        for (int i = 0; i < steps; i++) {
            int[] r = scan.get(scanStep);
            scanStep = (scanStep + 1) % scan.size();
            for (FaceCandidate f : net.run(colour, r[0], r[1], r[2], r[3], SCAN_SCORE)) {
                if (seen(found, f)) continue;
                FaceCandidate confirmed = closer(colour, f.box());
                if (confirmed != null) addNew(found, confirmed);
            }
        }
        followed = found.stream().sorted(Comparator.comparingDouble((FaceCandidate f) -> f.box().area()).reversed())
                .limit(MAX_FOLLOWED).map(FaceCandidate::box).toList();
        return found;
    }

    /** The face near {@code b} in a look at {@value #FOLLOW_WIDTHS} of its widths, scored as usual; null when none. */
    private FaceCandidate closer(Mat colour, Box b) {
        double side = Math.max(MIN_LOOK, b.width() * FOLLOW_WIDTHS);
        int n = (int) Math.round(side);
        List<FaceCandidate> near = net.run(colour, (int) Math.round(b.centreX() - side / 2), (int) Math.round(b.centreY() - side / 2), n, n);
        return near.stream().filter(f -> FacePicker.plausible(b, f.box())).max(Comparator.comparingDouble(FaceCandidate::confidence)).orElse(null);
    }

    /** The scan's regions {x, y, w, h}: the whole frame first, then the tiles row by row. */
    static List<int[]> scan(int w, int h) {
        List<int[]> out = new ArrayList<>();
        out.add(new int[] {0, 0, w, h});
        int side = (int) Math.round(TILE * w), overlap = (int) Math.round(OVERLAP * w);
        for (int y : starts(h, side, overlap))
            for (int x : starts(w, side, overlap)) out.add(new int[] {x, y, side, side});
        return out;
    }

    /** Evenly spaced tile starts from 0 to size - side, at most side - overlap apart. */
    private static List<Integer> starts(int size, int side, int overlap) {
        if (side >= size) return List.of(0);
        int gaps = (int) Math.ceil((size - side) / (double) (side - overlap));
        List<Integer> out = new ArrayList<>();
        for (int i = 0; i <= gaps; i++) out.add((int) Math.round(i * (size - side) / (double) gaps));
        return out;
    }

    private static boolean seen(List<FaceCandidate> found, FaceCandidate f) {
        return found.stream().anyMatch(g -> g.box().iou(f.box()) > SAME_FACE_IOU);
    }

    private static void addNew(List<FaceCandidate> found, FaceCandidate f) {
        if (!seen(found, f)) found.add(f);
    }

    @Override public void close() { net.close(); }
}
