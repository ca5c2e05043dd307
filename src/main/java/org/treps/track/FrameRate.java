package org.treps.track;

/** A frame source that knows its nominal rate (replays; cameras that report one). */
public interface FrameRate {
    double fps();
}
