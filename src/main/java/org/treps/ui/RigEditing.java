package org.treps.ui;

import java.util.ArrayList;
import java.util.List;
import org.treps.model.BadInputException;
import org.treps.model.CameraPose;
import org.treps.model.CameraRig;
import org.treps.model.CameraSettings;
import org.treps.model.RigCamera;

/**
 * The calibration dialog's cameras while they are edited: the settings every camera shares (detector, smoothing,
 * centre, distance scale...) and each camera's own index, field of view, capture size and pose. One camera is
 * selected; the settings form shows the shared settings with that camera's own values in them, and an edit there
 * goes to that camera when it is one of its own values, to all cameras otherwise. A change that would give two
 * cameras the same pose is refused, as the settings file would refuse it.
 */
final class RigEditing {
    /** Camera 0's settings, which are also the shared ones (the single-camera keys of the settings file). */
    private CameraSettings shared;
    private final List<RigCamera> cameras = new ArrayList<>();
    private int selected;

    RigEditing(CameraSettings shared, CameraRig rig) {
        this.shared = shared;
        cameras.add(RigCamera.of(shared));
        for (int i = 1; i < rig.size(); i++) cameras.add(rig.get(i));
    }

    int size() { return cameras.size(); }

    int selected() { return selected; }

    RigCamera camera(int i) { return cameras.get(i); }

    /** What the form shows and a tracker of the selected camera reads. */
    CameraSettings selectedSettings() { return cameras.get(selected).applyTo(shared); }

    /** The settings file's single-camera part: camera 0 and everything the cameras share. */
    CameraSettings shared() { return shared; }

    void select(int i) {
        if (i < 0 || i >= cameras.size()) throw new IndexOutOfBoundsException(i);
        selected = i;
    }

    /** Takes an edit of the selected camera's settings; throws (and keeps the old values) if the rig would be invalid. */
    void update(CameraSettings edited) {
        List<RigCamera> next = new ArrayList<>(cameras);
        next.set(selected, RigCamera.of(edited));
        CameraSettings nextShared = next.get(0).applyTo(edited);
        new CameraRig(next);
        cameras.clear();
        cameras.addAll(next);
        shared = nextShared;
    }

    /**
     * A new camera beside the last one (40 cm to its right, the next free device index), selected. Its pose is a
     * placeholder to be measured; it only has to differ from the others.
     */
    void add() {
        if (cameras.size() >= org.treps.track.CameraSettingsFile.MAX_CAMERAS)
            throw new BadInputException("a rig has at most " + org.treps.track.CameraSettingsFile.MAX_CAMERAS + " cameras");
        RigCamera last = cameras.get(cameras.size() - 1);
        int index = cameras.stream().mapToInt(RigCamera::index).max().orElse(-1) + 1;
        CameraPose p = last.pose();
        CameraPose pose = new CameraPose(Math.min(10, p.xM() + 0.4), p.yM(), p.zM(), p.yawDegrees(), p.pitchDegrees());
        List<RigCamera> next = new ArrayList<>(cameras);
        next.add(new RigCamera(index, last.fovDegrees(), last.windowSize(), pose));
        new CameraRig(next);
        cameras.add(next.get(next.size() - 1));
        selected = cameras.size() - 1;
    }

    /** Removes the selected camera; camera 0 carries the shared settings and stays. */
    void removeSelected() {
        if (selected == 0) throw new BadInputException("camera 0 carries the shared settings and cannot be removed; remove the others");
        cameras.remove(selected);
        selected = Math.min(selected, cameras.size() - 1);
    }

    CameraRig rig() { return new CameraRig(cameras); }

    /** One line for the selected camera: which of how many, its device and pose. */
    String describeSelected() {
        RigCamera c = cameras.get(selected);
        return "Camera " + selected + " of " + cameras.size() + ": index " + c.index() + " at " + c.pose()
                + (selected == 0 ? " (its other settings are every camera's)" : "");
    }
}
