package org.treps.model;

import java.util.List;

/**
 * The cameras that watch the visitors, in order; the first is the one today's single-camera settings describe.
 * Immutable. Two cameras at the same pose are refused: they would see the same rays, so they could not triangulate,
 * and the pose was most likely copied and not measured.
 */
public record CameraRig(List<RigCamera> cameras) {
    public CameraRig {
        cameras = List.copyOf(cameras);
        if (cameras.isEmpty()) throw new BadInputException("a camera rig needs at least one camera");
        for (int i = 0; i < cameras.size(); i++)
            for (int j = 0; j < i; j++)
                if (cameras.get(i).pose().sameAs(cameras.get(j).pose()))
                    throw new BadInputException("cameras " + j + " and " + i + " have the same pose " + cameras.get(i).pose()
                            + "; measure where each one is");
    }

    /** One camera, as the settings describe it. */
    public static CameraRig single(CameraSettings s) { return new CameraRig(List.of(RigCamera.of(s))); }

    public int size() { return cameras.size(); }

    public RigCamera get(int i) { return cameras.get(i); }
}
