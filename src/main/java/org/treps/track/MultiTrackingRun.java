package org.treps.track;

import java.util.ArrayList;
import java.util.List;
import java.util.function.Consumer;
import java.util.function.ObjIntConsumer;
import org.treps.model.BadInputException;
import org.treps.model.CameraRig;
import org.treps.model.CameraSettings;
import org.treps.model.CameraSettings.WindowSize;

/**
 * Several cameras' recordings tracked in step on the calling thread, for the command line and the tests: frame i of
 * every replay is one moment (they were recorded together, or made together), each camera's faces are found by its
 * {@link CameraObserver} and the moment is fused once. Deterministic. (Live cameras run on a thread each, in
 * {@link FusedTracker}.)
 */
public final class MultiTrackingRun {
    private MultiTrackingRun() {}

    /**
     * Tracks until a source ends or {@code maxSeconds} of source time have passed.
     *
     * @param sources one per camera of {@code rig}, in its order; closed by the caller
     * @param fit     when not null, frames larger than this window are scaled down to fit it first
     * @return the number of moments fused
     */
    public static int track(List<FrameSource> sources, CameraRig rig, CameraSettings settings, WindowSize fit, double maxSeconds,
                            Consumer<FusedEvent> out) {
        return track(sources, rig, settings, fit, maxSeconds, out, (frame, camera) -> {});
    }

    /**
     * As above; {@code frames} also sees every camera's frame (after fitting, in camera orientation) with the camera's
     * index once it is observed, before the moment it belongs to is fused and handed to {@code out}.
     */
    public static int track(List<FrameSource> sources, CameraRig rig, CameraSettings settings, WindowSize fit, double maxSeconds,
                            Consumer<FusedEvent> out, ObjIntConsumer<Frame> frames) {
        if (sources.size() != rig.size())
            throw new BadInputException(sources.size() + " sources for " + rig.size() + " cameras: give one --replay or --camera per camera in the settings");
        List<CameraObserver> observers = new ArrayList<>();
        try {
            for (int i = 0; i < rig.size(); i++) observers.add(new CameraObserver(i, rig.get(i), settings));
            VisitorFusion fusion = new VisitorFusion(settings);
            double start = Double.NaN;
            int n = 0;
            while (true) {
                List<CameraView> views = new ArrayList<>();
                boolean ended = false;
                for (int i = 0; i < sources.size() && !ended; i++) {
                    Frame raw = sources.get(i).next();
                    if (raw == null) {
                        ended = true;
                        break;
                    }
                    Frame frame = fit == null ? raw : TrackingRun.fitted(raw, fit);
                    try {
                        if (Double.isNaN(start)) start = frame.seconds();
                        if (frame.seconds() - start > maxSeconds) ended = true;
                        else {
                            observers.get(i).follow(fusion.ownerBox(i));
                            views.add(observers.get(i).observe(frame));
                            frames.accept(frame, i);
                        }
                    } finally {
                        raw.close();
                        frame.close();
                    }
                }
                if (ended) return n;
                out.accept(fusion.update(views));
                n++;
            }
        } finally {
            for (CameraObserver o : observers) o.close();
        }
    }
}
