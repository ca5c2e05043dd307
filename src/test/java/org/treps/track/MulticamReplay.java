package org.treps.track;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.net.URISyntaxException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.treps.model.CameraRig;
import org.treps.model.CameraSettings;
import org.treps.model.RigCamera;
import org.treps.track.WindowEye.Vec;

/** The several-camera replay (make_multicam_replays.py) with its truth in metres, run through the fused tracker. */
final class MulticamReplay {
    /** One row of truth.csv: the first visitor's eye, which cameras show it, and the second visitor. */
    record Truth(int frame, Vec eye, boolean[] seen, Vec second, String secondSeen) {
        int seenBy() {
            int n = 0;
            for (boolean b : seen) n += b ? 1 : 0;
            return n;
        }
    }

    record Step(Truth truth, FusedEvent event) {}

    final Path folder;
    final List<Truth> truth = new ArrayList<>();
    final CameraRig rig;
    final CameraSettings settings;

    MulticamReplay() {
        try {
            folder = Path.of(MulticamReplay.class.getResource("/track/multicam_arc/truth.csv").toURI()).getParent();
            List<String> lines = Files.readAllLines(folder.resolve("truth.csv"));
            for (String line : lines.subList(1, lines.size())) {
                String[] f = line.split(",", -1);
                boolean[] seen = {f[5].equals("1"), f[9].equals("1"), f[13].equals("1")};
                Vec second = f[17].equals("1") ? new Vec(d(f[18]), d(f[19]), d(f[20])) : null;
                truth.add(new Truth(Integer.parseInt(f[0]), new Vec(d(f[2]), d(f[3]), d(f[4])), seen, second, f[21]));
            }
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        } catch (URISyntaxException e) {
            throw new IllegalStateException(e);
        }
        rig = CameraSettingsFile.loadRig(folder.resolve("rig.properties"));
        settings = CameraSettingsFile.load(folder.resolve("rig.properties"));
    }

    private static double d(String s) { return Double.parseDouble(s); }

    /** The cameras {@code which} of the rig (e.g. 0 alone, or 0 and 2), tracked in step. */
    List<Step> run(int... which) { return run(settings, which); }

    /** The same with other shared settings (a calibrated distance scale). */
    List<Step> run(CameraSettings settings, int... which) {
        List<RigCamera> cams = new ArrayList<>();
        List<FrameSource> sources = new ArrayList<>();
        for (int k : which) {
            cams.add(rig.get(k));
            sources.add(new ImageSequenceSource(folder.resolve("cam" + k), 30, false));
        }
        List<Step> steps = new ArrayList<>();
        try {
            MultiTrackingRun.track(sources, new CameraRig(cams), settings, null, Double.POSITIVE_INFINITY,
                    e -> steps.add(new Step(truth.get(e.frameIndex()), e)));
        } finally {
            for (FrameSource s : sources) s.close();
        }
        return steps;
    }

    /** How many of {@code which} show the first visitor in this frame. */
    static int seenBy(Truth t, int... which) {
        int n = 0;
        for (int k : which) n += t.seen()[k] ? 1 : 0;
        return n;
    }
}
