package org.treps.track;

import org.treps.model.BadInputException;

/**
 * No camera at the index, or the camera stopped delivering frames. The message says what happened and that
 * the program carries on without head tracking; the viewer falls back to the mouse.
 */
public class CameraUnavailableException extends BadInputException {
    private static final long serialVersionUID = 1L;

    public CameraUnavailableException(String problem) {
        super(problem);
    }

    static CameraUnavailableException notFound(int index) {
        return new CameraUnavailableException("No camera found at index " + index + "; head tracking is off, the mouse moves the light");
    }

    static CameraUnavailableException stopped(int index) {
        return new CameraUnavailableException("Camera " + index + " stopped delivering frames; head tracking is off, the mouse moves the light");
    }
}
