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
 * <p>
 * In a busy room BlazeFace scores patches of the background (a lit tower, a framed photograph) as high as a far
 * visitor, and the same patch comes back for several frames. So a new face is asked about by the face mesh
 * ({@link FacePresence}) in {@value #CONFIRMATIONS} consecutive frames before it is reported (in one when the mesh is
 * sure), and a reported one again every {@value #RECHECK_FRAMES} frames. The owner of the view (told through {@link #owner}) is always followed,
 * then the largest others. Measured in docs/head-tracking.md. Not thread-safe (it remembers the last frame's faces).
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
    /** A new face is reported once the face mesh has agreed in this many consecutive frames. */
    static final int CONFIRMATIONS = 2;
    /** A reported face is asked about again after this many frames (a false face that got through is dropped within 1 s). */
    static final int RECHECK_FRAMES = 30;
    /** The face mesh's presence score a face needs. */
    static final double MIN_PRESENCE = 0.5;
    /**
     * A presence this sure confirms a new face at once (logit 10; 70% of real faces' looks in the replays reach it, no
     * false face's did: the highest of 336 was logit 5.4), so most visitors are not held back a frame.
     */
    static final double SURE_PRESENCE = 1 / (1 + Math.exp(-10));

    /**
     * A weak scan candidate (below BlazeFace's own score) that the closer look or the face mesh turned down is not
     * looked at again for this many frames where the scan finds the same patch again (same place and size, IoU
     * {@value #SAME_PATCH_IOU}): a busy wall's patches come back at every scan, and their closer looks were most of an
     * empty camera's cost (cam0 of the arc replay: 29 weak candidates a full scan, 26 of them turned down by the closer
     * look). A real face scored as weak is looked at again once it moves off the patch, or after a second.
     */
    static final int REJECTED_FRAMES = 30;
    /** How much a scan candidate must overlap a turned-down one to be the same patch. */
    static final double SAME_PATCH_IOU = 0.5;
    /** At most this many turned-down patches are remembered (the oldest go first). */
    static final int MAX_REJECTED = 64;

    /** A patch turned down, and the frame until which the scan passes over it. */
    private record Rejected(Box box, int until) {}

    /** A face being followed: its box, the frames in a row the face mesh agreed (up to CONFIRMATIONS), frames since it last asked. */
    private record Followed(FaceCandidate face, int confirmations, int sinceCheck) {
        Box box() { return face.box(); }
    }

    private final BlazeFaceDetector net = new BlazeFaceDetector(BlazeFaceDetector.Model.SHORT_RANGE);
    private final FacePresence presence = new FacePresence();
    private List<Followed> lastFound = List.of();
    private Box owner;
    private int scanStep;
    private int lastWidth, lastHeight;
    private final List<Rejected> rejected = new ArrayList<>();
    private int frame;
    /** How many closer looks this detector has made (for the tests: what the memory of turned-down patches saves). */
    private long closerLooks;

    @Override public void owner(Box owner) { this.owner = owner; }

    @Override public List<FaceCandidate> detect(Mat colour, Mat prepared) {
        int w = colour.cols(), h = colour.rows();
        if (w != lastWidth || h != lastHeight) {
            lastFound = List.of();
            owner = null;
            scanStep = 0;
            rejected.clear();
            lastWidth = w;
            lastHeight = h;
        }
        frame++;
        rejected.removeIf(p -> p.until() < frame);
        List<Followed> toFollow = followed(lastFound, owner);
        List<Followed> found = new ArrayList<>();
        for (Followed f : toFollow) {
            FaceCandidate c = closer(colour, f.box());
            if (c == null || seen(found, c)) continue;
            boolean ask = f.confirmations() < CONFIRMATIONS || f.sinceCheck() + 1 >= RECHECK_FRAMES;
            if (!ask) found.add(new Followed(c, f.confirmations(), f.sinceCheck() + 1));
            else {
                int agreed = agreement(colour, c);
                if (agreed > 0) found.add(new Followed(c, Math.min(CONFIRMATIONS, f.confirmations() + agreed), 0));
            }
        }
        List<int[]> scan = scan(w, h);
        boolean anyReported = toFollow.stream().anyMatch(f -> f.confirmations() >= CONFIRMATIONS);
        int steps = anyReported ? 1 : ACQUIRE_STEPS;
        for (int i = 0; i < steps; i++) {
            int[] r = scan.get(scanStep);
            scanStep = (scanStep + 1) % scan.size();
            for (FaceCandidate f : net.run(colour, r[0], r[1], r[2], r[3], SCAN_SCORE)) {
                if (seen(found, f)) continue;
                boolean weak = f.confidence() < BlazeFaceDetector.MIN_SCORE;
                if (weak && rejected.stream().anyMatch(p -> p.box().iou(f.box()) > SAME_PATCH_IOU)) continue;
                FaceCandidate confirmed = closer(colour, f.box());
                if (confirmed != null && seen(found, confirmed)) continue;
                int agreed = confirmed == null ? 0 : agreement(colour, confirmed);
                if (agreed > 0) found.add(new Followed(confirmed, Math.min(CONFIRMATIONS, agreed), 0));
                else if (weak) {
                    if (rejected.size() >= MAX_REJECTED) rejected.remove(0);
                    rejected.add(new Rejected(f.box(), frame + REJECTED_FRAMES));
                }
            }
        }
        lastFound = found;
        return found.stream().filter(f -> f.confirmations() >= CONFIRMATIONS).map(Followed::face).toList();
    }

    /** The owner's face first (whatever its size), then the largest others, at most MAX_FOLLOWED. */
    private static List<Followed> followed(List<Followed> last, Box owner) {
        Followed mine = owner == null ? null
                : last.stream().filter(f -> f.box().iou(owner) > SAME_FACE_IOU).max(Comparator.comparingDouble(f -> f.box().iou(owner))).orElse(null);
        List<Followed> out = new ArrayList<>();
        if (mine != null) out.add(mine);
        last.stream().filter(f -> f != mine).sorted(Comparator.comparingDouble((Followed f) -> f.box().area()).reversed())
                .limit(MAX_FOLLOWED - out.size()).forEach(out::add);
        return out;
    }

    /** How many confirmations the face mesh's look at {@code c} is worth: 0 (not a face), 1, or all of them when it is sure. */
    private int agreement(Mat colour, FaceCandidate c) {
        double p = presence.of(colour, c);
        return p >= SURE_PRESENCE ? CONFIRMATIONS : p >= MIN_PRESENCE ? 1 : 0;
    }

    /** The face near {@code b} in a look at {@value #FOLLOW_WIDTHS} of its widths, scored as usual; null when none. */
    private FaceCandidate closer(Mat colour, Box b) {
        closerLooks++;
        return look(net, colour, b, FOLLOW_WIDTHS);
    }

    /** The face near {@code b} in a square of {@code widths} of its widths (KeypointScaleDump measures other widths). */
    static FaceCandidate look(BlazeFaceDetector net, Mat colour, Box b, double widths) {
        double side = Math.max(MIN_LOOK, b.width() * widths);
        int n = (int) Math.round(side);
        List<FaceCandidate> near = net.run(colour, (int) Math.round(b.centreX() - side / 2), (int) Math.round(b.centreY() - side / 2), n, n);
        return near.stream().filter(f -> FacePicker.plausible(b, f.box())).max(Comparator.comparingDouble(FaceCandidate::confidence)).orElse(null);
    }

    long closerLooks() { return closerLooks; }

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

    private static boolean seen(List<Followed> found, FaceCandidate f) {
        return found.stream().anyMatch(g -> g.box().iou(f.box()) > SAME_FACE_IOU);
    }

    @Override public void close() {
        net.close();
        presence.close();
    }
}
