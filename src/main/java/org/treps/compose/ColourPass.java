package org.treps.compose;

import org.treps.compose.colour.ColourCanvas;
import org.treps.model.Painting;
import org.treps.model.Stroke;
import org.treps.model.StrokeCursor;

/** The strokes' colours alone, in paint order: for a chain without stroke filters, which builds no heights from them. */
final class ColourPass {
    private ColourPass() {}

    static org.treps.model.RgbaImage composite(Painting painting, BuildOptions options) {
        BuildOptions.Colour c = options.colour();
        ColourCanvas canvas = c.mix().canvas(painting.width(), painting.height(), c.groundRgb());
        long done = 0;
        try (StrokeCursor cursor = painting.strokes()) {
            while (cursor.hasNext()) {
                if (options.cancelled().getAsBoolean()) throw new BuildCancelledException(done);
                Stroke s = cursor.next();
                canvas.paint(s.image(), s.x(), s.y());
                done++;
            }
        }
        return canvas.image();
    }
}
