package org.treps.track;

import java.util.List;

/**
 * What one camera saw in one frame: every face as a {@link Sighting}, stamped with the frame's capture time.
 * Immutable; made on that camera's tracker thread and handed to the fusion.
 *
 * @param camera          the camera's position in the rig, from 0
 * @param frameIndex      the frame's index in its source
 * @param timestampNanos  when the frame was captured, on the rig's shared clock
 * @param detectionMillis time spent preparing the frame and detecting its faces
 */
public record CameraView(int camera, int frameIndex, long timestampNanos, List<Sighting> sightings, double detectionMillis) {
    public CameraView {
        sightings = List.copyOf(sightings);
    }

    public double seconds() { return timestampNanos / 1e9; }
}
