package org.treps.compose;

import java.util.concurrent.CancellationException;

/** A build stopped because its cancel flag was raised; nothing was produced. */
public class BuildCancelledException extends CancellationException {
    private static final long serialVersionUID = 1L;

    public BuildCancelledException(long strokesDone) {
        super("build cancelled after " + strokesDone + " strokes");
    }
}
