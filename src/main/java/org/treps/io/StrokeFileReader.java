package org.treps.io;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.treps.model.BadInputException;
import org.treps.model.Painting;
import org.treps.model.Progress;
import org.treps.model.StrokeCursor;
import org.treps.model.StrokeSource;
import org.treps.model.StrokeStats;

/**
 * Reads a stroke painting in format v1 (docs/stroke-format.md). {@link #read} makes one validating
 * pass over painting.xml, keeping counts, a packed id set and, while they fit
 * {@link StrokeFileScan#KEEP_BYTES}, the checked strokes themselves, so a build reads the file once; the
 * strokes of a larger painting are parsed again, lazily, each time they are opened: a million-stroke
 * painting never sits in memory.
 */
public final class StrokeFileReader {
    private StrokeFileReader() {}

    /**
     * Validates {@code paintingXml}, the images it names, and returns the painting.
     *
     * @throws BadInputException naming the file, the line and the stroke when anything is wrong
     */
    public static Painting read(Path paintingXml) {
        return read(paintingXml, Progress.NONE);
    }

    /** As {@link #read(Path)}; {@code progress} hears bytes of painting.xml checked out of its size. */
    public static Painting read(Path paintingXml, Progress progress) {
        return read(paintingXml, progress, StrokeFileScan.KEEP_BYTES);
    }

    /** As {@link #read(Path, Progress)}, keeping the checked strokes in memory while they fit {@code keepBytes}. */
    static Painting read(Path paintingXml, Progress progress, long keepBytes) {
        return read(paintingXml, progress, keepBytes, false);
    }

    /** As {@link #read(Path, Progress)}, for a build: the first atlas pages start decoding as the scan meets them. */
    static Painting readToBuild(Path paintingXml, Progress progress) {
        return read(paintingXml, progress, StrokeFileScan.KEEP_BYTES, true);
    }

    private static Painting read(Path paintingXml, Progress progress, long keepBytes, boolean decodeAhead) {
        StrokeFileScan.Result scan = StrokeFileScan.scan(paintingXml, progress, keepBytes, decodeAhead);
        Path folder = scan.folder();
        String name = folder.getFileName() == null ? "painting" : folder.getFileName().toString();
        Path image = scan.image();
        List<Path> files = new ArrayList<>(List.of(folder, scan.file(), image));
        for (AtlasPage page : scan.pages().values()) files.add(page.file());
        return new Painting(name, folder, files, scan.header().width(), scan.header().height(),
                () -> ImageFiles.read(image), new FileStrokeSource(scan));
    }

    /** Strokes the scan kept, or streamed from the file, every {@link #open()} parsing it again from the top. */
    private static final class FileStrokeSource implements StrokeSource {
        private final StrokeFileScan.Result scan;

        FileStrokeSource(StrokeFileScan.Result scan) {
            this.scan = scan;
        }

        @Override public StrokeStats stats() { return scan.stats(); }

        @Override public StrokeCursor open() { return new StrokeFileCursor(scan); }
    }
}
