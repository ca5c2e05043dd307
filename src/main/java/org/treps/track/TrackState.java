package org.treps.track;

/** What the smoothed eye point is doing. */
public enum TrackState {
    /** Following the detected face. */
    TRACKING,
    /** The face was found again; the point glides from where it was to the face. */
    RECOVERING,
    /** The face is lost; the point stays where it was last seen. */
    HOLDING,
    /** Lost for longer than the hold time; the point eases back to the calibrated centre. */
    EASING,
    /** No face (yet, or for a long time): the point rests at the centre. */
    CENTRED
}
