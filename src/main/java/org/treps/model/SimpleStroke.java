package org.treps.model;

/** A stroke known only by its image: enough to build its height, not to repaint it. */
public final class SimpleStroke extends Stroke {
    public SimpleStroke(Placement placement, StrokeImageSource images) {
        super(placement, images);
    }

    @Override public String toString() { return "SimpleStroke" + placement(); }
}
