package org.treps.render.reference;

import java.util.concurrent.CancellationException;

/** A render stopped because its {@link CancelToken} was cancelled; it produced no picture. */
public class RenderCancelledException extends CancellationException {
    private static final long serialVersionUID = 1L;

    public RenderCancelledException(int row, int rowsDone) {
        super("render cancelled before row " + row + " with " + rowsDone + " rows done");
    }
}
