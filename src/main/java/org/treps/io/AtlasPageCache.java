package org.treps.io;

import java.util.Iterator;
import java.util.LinkedHashMap;
import java.util.Map;
import org.treps.model.BadInputException;
import org.treps.model.RgbaImage;
import org.treps.model.Stroke;
import org.treps.model.StrokeImageSource;

/**
 * Stroke pixels cut from atlas pages on disk. A page is decoded the first time a stroke needs it and
 * kept while later strokes still use it: the cursor reports each stroke it hands out, and pages whose
 * last use lies behind it are dropped. A byte budget bounds the pages held at once (least recently
 * used goes first), so strokes that hop between many pages cost decoding time, never memory.
 * Thread-safe: strokes of one cursor may be read from several threads.
 */
final class AtlasPageCache implements StrokeImageSource {
    private final Map<Integer, AtlasPage> pages;
    private final long budgetPixels;
    private final LinkedHashMap<Integer, RgbaImage> decoded = new LinkedHashMap<>(16, 0.75f, true);
    private long heldPixels;
    private int decodes;
    private boolean closed;

    AtlasPageCache(Map<Integer, AtlasPage> pages) {
        this.pages = pages;
        // a quarter of the heap for pages, at most 64 MB; one page is always allowed
        long bytes = Math.min(64L << 20, Runtime.getRuntime().maxMemory() / 4);
        this.budgetPixels = bytes / Integer.BYTES;
    }

    @Override public synchronized RgbaImage read(Stroke stroke) {
        AtlasPage page = pages.get(stroke.atlasPage());
        if (page == null) throw new BadInputException(null, "stroke " + stroke.id() + ": atlas " + stroke.atlasPage() + " is not declared");
        RgbaImage image = decoded.get(page.id());
        if (image == null) {
            image = decode(page);
            if (!closed && stroke.index() <= page.lastUse()) keep(page.id(), image);
        }
        if (!page.contains(stroke.sourceX(), stroke.sourceY(), stroke.width(), stroke.height()))
            throw new BadInputException(page.file(), "stroke " + stroke.id() + ": atlas rectangle lies outside the page");
        return StrokeImageSource.crop(image, stroke.sourceX(), stroke.sourceY(), stroke.width(), stroke.height());
    }

    /** The cursor has handed out the stroke at paint-order {@code index}: pages used only before it go. */
    synchronized void reached(int index) {
        Iterator<Map.Entry<Integer, RgbaImage>> it = decoded.entrySet().iterator();
        while (it.hasNext()) {
            Map.Entry<Integer, RgbaImage> e = it.next();
            if (pages.get(e.getKey()).lastUse() < index) {
                heldPixels -= pixels(e.getValue());
                it.remove();
            }
        }
    }

    synchronized void close() {
        closed = true;
        decoded.clear();
        heldPixels = 0;
    }

    /** How many times a page was decoded; tests use it to see pages are not decoded again and again. */
    synchronized int decodes() { return decodes; }

    synchronized int pagesHeld() { return decoded.size(); }

    private RgbaImage decode(AtlasPage page) {
        RgbaImage image = ImageFiles.read(page.file());
        decodes++;
        if (image.width() != page.width() || image.height() != page.height())
            throw new BadInputException(page.file(), "atlas page changed while reading: now " + image.width() + "x" + image.height()
                    + ", was " + page.width() + "x" + page.height());
        return image;
    }

    private void keep(int id, RgbaImage image) {
        decoded.put(id, image);
        heldPixels += pixels(image);
        Iterator<Map.Entry<Integer, RgbaImage>> it = decoded.entrySet().iterator();
        while (heldPixels > budgetPixels && decoded.size() > 1 && it.hasNext()) {
            Map.Entry<Integer, RgbaImage> e = it.next();
            if (e.getKey() == id) continue;
            heldPixels -= pixels(e.getValue());
            it.remove();
        }
    }

    private static long pixels(RgbaImage image) {
        return (long) image.width() * image.height();
    }
}
