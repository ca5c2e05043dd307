package org.treps.track;

/**
 * What triangulation has taught about how far one visitor's face size misreads their distance: the ratio of the
 * triangulated depth to the face-size depth (a child's or a wide face's pupils are not 63 mm apart; the detector's eye
 * keypoints are not exactly the pupils). The ratio belongs to the face, not to the camera that saw it (their fields of
 * view are calibrated), so every camera's triangulated sightings teach the same figure: a visitor seen by two cameras
 * for a quarter of a second gives some 16 ratios. A single ratio is as noisy as the face size (3-4 % a frame for a
 * 20 px face), so the figure is their plain mean, over the last {@value #MEMORY} at most (a face that turns or a hat
 * taken off changes it slowly). Not thread-safe.
 */
final class FaceScale {
    /** The mean runs over at most this many ratios (two seconds of two cameras). */
    static final int MEMORY = 120;

    private double value = 1;
    private int count;

    /** One triangulated sighting's ratio of true depth to face-size depth. */
    void learn(double ratio) {
        if (!(ratio > 0) || Double.isInfinite(ratio)) return;
        count = Math.min(MEMORY, count + 1);
        value += (ratio - value) / count;
    }

    /** The scale to multiply a face-size depth by: 1 until triangulation has taught one. */
    double value() { return value; }

    boolean known() { return count > 0; }
}
