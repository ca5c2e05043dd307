package org.treps.io;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.BitSet;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import java.util.TreeSet;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Future;
import org.treps.io.StrokeXmlParser.AtlasDeclaration;
import org.treps.io.StrokeXmlParser.Header;
import org.treps.io.StrokeXmlParser.Item;
import org.treps.io.StrokeXmlParser.StrokeRecord;
import org.treps.model.BadInputException;
import org.treps.model.Progress;
import org.treps.model.RgbaImage;
import org.treps.model.Sizes;
import org.treps.model.Stroke.Placement;
import org.treps.model.StrokeStats;

/**
 * The validating first pass over a painting.xml: reads every element once, keeps only counts, the
 * atlas pages and a packed id set, and fails on the first problem it can name. Atlas elements may
 * come anywhere at the top level, so rectangles that use a page not yet declared are checked
 * against the page once it is (the widest and tallest use of each page is enough to know).
 */
final class StrokeFileScan {
    /** Most distinct atlas page ids one painting may declare or use. */
    static final int MAX_ATLAS_PAGES = 4096;
    /** Most strokes in one file; the packed id set needs 8 bytes each. */
    static final int MAX_STROKES = 20_000_000;

    /**
     * Strokes kept in memory from this pass while their estimated size stays under this, so a build reads
     * the file once (the second parse cost ~0.2 s of a 2 s whole-process build of a 5,000-stroke painting);
     * a larger painting is parsed again on every open, never held.
     */
    static final long KEEP_BYTES = 32L << 20;
    /** Rough heap bytes of one kept stroke and of one of its control points. */
    private static final int STROKE_BYTES = 200, POINT_BYTES = 48;

    /**
     * What the pass found: enough to open the painting and stream its strokes again; {@code strokes} holds
     * them all, checked, when they fitted {@link #KEEP_BYTES}, else it is null.
     */
    record Result(Path file, Path folder, Header header, Path image, Map<Integer, AtlasPage> pages, StrokeStats stats,
                  List<StrokeRecord> strokes, EarlyPages early) {}

    /**
     * Atlas pages decoding on a background thread since the scan met their declaration, for a painting
     * opened to be built: the decode of the first pages overlaps the rest of the scan. The first cursor
     * takes them; a failure is reported when a stroke asks for that page, as for any page decoded ahead.
     */
    static final class EarlyPages {
        private Map<Integer, Future<RgbaImage>> pages = new HashMap<>();

        synchronized Map<Integer, Future<RgbaImage>> take() {
            Map<Integer, Future<RgbaImage>> taken = pages;
            pages = Map.of();
            return taken;
        }
    }

    /** The furthest reach into one atlas page seen so far, with the stroke that reached it. */
    private static final class PageUse {
        final int firstStrokeId;
        final int firstLine;
        long right;
        int rightId;
        int rightLine;
        long bottom;
        int bottomId;
        int bottomLine;
        int lastUse = -1;

        PageUse(int firstStrokeId, int firstLine) {
            this.firstStrokeId = firstStrokeId;
            this.firstLine = firstLine;
        }
    }

    private final Path file;
    private final Path folder;
    private final Map<Integer, AtlasPage> declared = new TreeMap<>();
    private final Map<Integer, PageUse> uses = new HashMap<>();
    private final StrokeIdSet ids = new StrokeIdSet();
    private final BitSet layers = new BitSet();
    private int strokes;
    private int smooth;
    private List<StrokeRecord> kept = new ArrayList<>();
    private long keptBytes;
    private long keepBytes = KEEP_BYTES;
    private boolean decodeAhead;
    private final EarlyPages early = new EarlyPages();
    private ExecutorService decoder;
    private long earlyPixels;

    private StrokeFileScan(Path file) {
        this.file = file;
        Path parent = file.toAbsolutePath().normalize().getParent();
        this.folder = parent;
    }

    /** Validates {@code xmlFile} and everything it names. */
    static Result scan(Path xmlFile) {
        return scan(xmlFile, Progress.NONE);
    }

    /** As {@link #scan(Path)}, reporting bytes of the xml read so far. */
    static Result scan(Path xmlFile, Progress progress) {
        return scan(xmlFile, progress, KEEP_BYTES);
    }

    /** As {@link #scan(Path, Progress)}, keeping the strokes while they fit {@code keepBytes} (tests try 0). */
    static Result scan(Path xmlFile, Progress progress, long keepBytes) {
        return scan(xmlFile, progress, keepBytes, false);
    }

    /** As {@link #scan(Path, Progress, long)}; with {@code decodeAhead} the first pages start decoding when declared. */
    static Result scan(Path xmlFile, Progress progress, long keepBytes, boolean decodeAhead) {
        StrokeFileScan scan = new StrokeFileScan(xmlFile);
        scan.keepBytes = keepBytes;
        scan.decodeAhead = decodeAhead;
        return scan.run(progress);
    }

    private Result run(Progress progress) {
        try (StrokeXmlParser parser = new StrokeXmlParser(file, progress)) {
            Header header = parser.header();
            String sizeProblem = Sizes.problem(header.width(), header.height());
            if (sizeProblem != null) throw new BadInputException(file, header.line(), "painting " + sizeProblem);
            Path image = resolve(header.image(), header.line(), "painting image");
            requireFile(image, header.line(), "painting image");
            int[] size = imageSize(image, header.line(), "painting image");
            if (size[0] != header.width() || size[1] != header.height())
                throw new BadInputException(file, header.line(), "painting image " + header.image() + " is " + size[0] + "x" + size[1]
                        + " but the painting is " + header.width() + "x" + header.height());
            for (Item item = parser.next(); item != null; item = parser.next()) {
                if (item instanceof AtlasDeclaration a) declare(a);
                else count((StrokeRecord) item);
            }
            return new Result(file, folder, header, image, finish(), stats(), kept == null ? null : List.copyOf(kept), early);
        } catch (RuntimeException e) {
            for (Future<RgbaImage> f : early.take().values()) f.cancel(true);
            throw e;
        } finally {
            if (decoder != null) decoder.shutdown();
        }
    }

    private void declare(AtlasDeclaration a) {
        if (declared.containsKey(a.id()))
            throw new BadInputException(file, a.line(), "atlas " + a.id() + ": declared twice");
        if (declared.size() >= MAX_ATLAS_PAGES)
            throw new BadInputException(file, a.line(), "atlas " + a.id() + ": more than " + MAX_ATLAS_PAGES + " atlas pages");
        Path page = resolve(a.file(), a.line(), "atlas " + a.id());
        requireFile(page, a.line(), "atlas " + a.id());
        int[] size = imageSize(page, a.line(), "atlas " + a.id());
        String problem = Sizes.problem(size[0], size[1]);
        if (problem != null) throw new BadInputException(file, a.line(), "atlas " + a.id() + ": page " + a.file() + " " + problem);
        AtlasPage declaredPage = new AtlasPage(a.id(), page, size[0], size[1], -1);
        declared.put(a.id(), declaredPage);
        long px = (long) size[0] * size[1];
        if (decodeAhead && earlyPixels + px <= AtlasPageCache.budgetPixels()) {
            earlyPixels += px;
            if (decoder == null) decoder = AtlasPageCache.decoderThread();
            early.pages.put(a.id(), decoder.submit(() -> ImageFiles.read(page)));
        }
        PageUse use = uses.get(a.id());
        // strokes read before this declaration: their widest and tallest reach must fit
        if (use != null) checkReach(declaredPage, use);
    }

    private void count(StrokeRecord s) {
        Placement p = s.placement();
        if (strokes == MAX_STROKES) throw new BadInputException(file, s.line(), "stroke " + p.id() + ": more than " + MAX_STROKES + " strokes");
        if (!ids.add(p.id(), s.line()))
            throw new BadInputException(file, s.line(), "stroke " + p.id() + ": duplicate id (an earlier stroke has the same id)");
        AtlasPage page = declared.get(p.atlasPage());
        if (page != null && !page.contains(p.sourceX(), p.sourceY(), p.width(), p.height())) throw outside(p, s.line(), page);
        PageUse use = uses.get(p.atlasPage());
        if (use == null) {
            if (uses.size() >= MAX_ATLAS_PAGES)
                throw new BadInputException(file, s.line(), "stroke " + p.id() + ": uses more than " + MAX_ATLAS_PAGES + " atlas pages");
            use = new PageUse(p.id(), s.line());
            uses.put(p.atlasPage(), use);
        }
        long right = (long) p.sourceX() + p.width();
        long bottom = (long) p.sourceY() + p.height();
        if (right > use.right) {
            use.right = right;
            use.rightId = p.id();
            use.rightLine = s.line();
        }
        if (bottom > use.bottom) {
            use.bottom = bottom;
            use.bottomId = p.id();
            use.bottomLine = s.line();
        }
        use.lastUse = p.index();
        if (p.layer() >= 0) layers.set(p.layer());
        if (s.smooth()) smooth++;
        strokes++;
        if (kept != null) {
            keptBytes += STROKE_BYTES + (long) POINT_BYTES * s.points().size();
            if (keptBytes <= keepBytes) kept.add(s);
            else kept = null;
        }
    }

    private Map<Integer, AtlasPage> finish() {
        for (Map.Entry<Integer, PageUse> e : uses.entrySet()) {
            if (!declared.containsKey(e.getKey())) {
                PageUse u = e.getValue();
                throw new BadInputException(file, u.firstLine, "stroke " + u.firstStrokeId + ": atlas " + e.getKey()
                        + " is not declared by any <atlas> element");
            }
        }
        int[] dup = ids.firstDuplicate();
        if (dup != null) throw new BadInputException(file, dup[1], "stroke " + dup[0] + ": duplicate id (an earlier stroke has the same id)");
        Map<Integer, AtlasPage> pages = new TreeMap<>();
        for (AtlasPage p : declared.values()) {
            PageUse u = uses.get(p.id());
            pages.put(p.id(), new AtlasPage(p.id(), p.file(), p.width(), p.height(), u == null ? -1 : u.lastUse));
        }
        return pages;
    }

    private StrokeStats stats() {
        TreeSet<Integer> layerSet = new TreeSet<>();
        for (int i = layers.nextSetBit(0); i >= 0; i = layers.nextSetBit(i + 1)) layerSet.add(i);
        return new StrokeStats(strokes, strokes - smooth, smooth, declared.size(), layerSet);
    }

    private void checkReach(AtlasPage page, PageUse use) {
        if (use.right > page.width())
            throw new BadInputException(file, use.rightLine, "stroke " + use.rightId + ": atlas rectangle reaches x=" + use.right
                    + ", outside atlas page " + page.id() + " (" + page.width() + "x" + page.height() + ")");
        if (use.bottom > page.height())
            throw new BadInputException(file, use.bottomLine, "stroke " + use.bottomId + ": atlas rectangle reaches y=" + use.bottom
                    + ", outside atlas page " + page.id() + " (" + page.width() + "x" + page.height() + ")");
    }

    private BadInputException outside(Placement p, int line, AtlasPage page) {
        return new BadInputException(file, line, "stroke " + p.id() + ": atlas rectangle " + p.sourceX() + "," + p.sourceY() + " "
                + p.width() + "x" + p.height() + " lies outside atlas page " + page.id() + " (" + page.width() + "x" + page.height() + ")");
    }

    private Path resolve(String name, int line, String what) {
        try {
            return FolderPaths.resolveInside(folder, name);
        } catch (FolderPaths.UnsafeNameException e) {
            throw new BadInputException(file, line, what + ": " + e.getMessage());
        }
    }

    /** The size from the image header; an unreadable image is reported at the element that names it. */
    private int[] imageSize(Path image, int line, String what) {
        try {
            return ImageFiles.size(image);
        } catch (BadInputException e) {
            throw new BadInputException(file, line, what + ": " + e.getMessage(), e);
        }
    }

    private void requireFile(Path p, int line, String what) {
        if (!Files.isRegularFile(p))
            throw new BadInputException(file, line, what + ": " + (Files.exists(p) ? p.getFileName() + " is not a regular file"
                    : "file " + folder.relativize(p) + " not found"));
    }
}
