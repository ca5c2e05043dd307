package org.treps.cli;

import java.nio.file.Path;
import java.util.function.Function;
import org.treps.model.NormalMap;
import org.treps.model.Painting;
import picocli.CommandLine;

/**
 * Where {@code render}, {@code view} and {@code kiosk} get a lit surface from a PAINTING argument. The
 * reader (io) and the Standard chain (compose) come from other parts of the build; the lead plugs them in
 * here, in one place, e.g. {@code READER = StrokeFileReader::read; NORMALS = p -> StandardChain.normals(p);}.
 * Until then a PAINTING argument is a usage error that points at --colour/--normal.
 */
public final class PaintingSurfaces {
    /** Reads a painting folder or file; null until wired. */
    public static volatile Function<Path, Painting> reader;
    /** Builds the normal map of a painting with the Standard chain (or the --chain given); null until wired. */
    public static volatile Function<Painting, NormalMap> normals;

    private PaintingSurfaces() {}

    /** The colour image and normal map of {@code painting}, or a usage error when building is not wired in. */
    static Surface build(Path painting, CommandLine cl) {
        Function<Path, Painting> r = reader;
        Function<Painting, NormalMap> n = normals;
        if (r == null || n == null)
            throw new CommandLine.ParameterException(cl, "building the surface from a painting (" + painting
                    + ") is not available in this build yet; pass --colour C.png --normal N.png");
        Painting p = r.apply(painting);
        return new Surface(p.colour(), n.apply(p));
    }

    record Surface(org.treps.model.RgbaImage colour, NormalMap normals) {}
}
