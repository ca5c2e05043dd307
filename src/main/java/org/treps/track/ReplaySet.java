package org.treps.track;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.treps.model.BadInputException;

/**
 * Several cameras' recordings that must be one session: each frame index one moment. Refuses, with a line naming
 * the replay, recordings of different lengths or frame rates (they were not recorded together, or one was cut).
 */
public final class ReplaySet {
    private ReplaySet() {}

    /** Opens every replay unpaced after checking that they agree; the caller closes the sources. */
    public static List<FrameSource> open(List<Path> replays, double fps) {
        List<FrameSource> out = new ArrayList<>();
        try {
            for (Path p : replays) {
                if (!Files.exists(p)) throw new BadInputException(p, "does not exist");
                out.add(FrameSources.replay(p, fps, false));
            }
            check(replays, out);
            return out;
        } catch (RuntimeException e) {
            for (FrameSource s : out) s.close();
            throw e;
        }
    }

    private static void check(List<Path> replays, List<FrameSource> sources) {
        Integer frames0 = frames(sources.get(0));
        double fps0 = sources.get(0) instanceof FrameRate r ? r.fps() : Double.NaN;
        for (int i = 1; i < sources.size(); i++) {
            Integer frames = frames(sources.get(i));
            if (frames0 != null && frames != null && !frames0.equals(frames))
                throw new BadInputException(replays.get(i), "has " + frames + " frames but " + replays.get(0) + " has " + frames0
                        + ": the replays of several cameras must be recorded together, frame for frame");
            double fps = sources.get(i) instanceof FrameRate r ? r.fps() : Double.NaN;
            if (Math.abs(fps - fps0) > 0.01 * fps0)
                throw new BadInputException(replays.get(i), String.format(Locale.ROOT,
                        "runs at %.2f fps but %s at %.2f fps: the replays of several cameras must share one frame rate", fps, replays.get(0), fps0));
        }
    }

    private static Integer frames(FrameSource s) {
        if (s instanceof ImageSequenceSource i) return i.frameCount();
        if (s instanceof VideoFileSource v) return v.frameCount();
        return null;
    }
}
