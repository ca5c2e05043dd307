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
    /** Pages being decoded ahead, on one background thread, while the strokes of earlier pages are built. */
    private final Map<Integer, java.util.concurrent.Future<RgbaImage>> ahead = new java.util.HashMap<>();
    private java.util.concurrent.ExecutorService decoder;
    private boolean aheadStarted;
    private long heldPixels;
    private int decodes;
    private boolean closed;

    AtlasPageCache(Map<Integer, AtlasPage> pages) {
        this(pages, Map.of());
    }

    /** As {@link #AtlasPageCache(Map)}, with pages already decoding ({@link StrokeFileScan.EarlyPages}). */
    AtlasPageCache(Map<Integer, AtlasPage> pages, Map<Integer, java.util.concurrent.Future<RgbaImage>> early) {
        this.pages = pages;
        this.budgetPixels = budgetPixels();
        ahead.putAll(early);
    }

    /** A quarter of the heap for pages, at most 64 MB, in pixels; one page is always allowed. */
    static long budgetPixels() {
        return Math.min(64L << 20, Runtime.getRuntime().maxMemory() / 4) / Integer.BYTES;
    }

    /** The one daemon thread pages are decoded ahead on. */
    static java.util.concurrent.ExecutorService decoderThread() {
        return java.util.concurrent.Executors.newSingleThreadExecutor(r -> {
            Thread t = new Thread(r, "treps-atlas-decoder");
            t.setDaemon(true);
            return t;
        });
    }

    /**
     * Starts decoding the other used pages, in id order, on a background thread, as many as fit the
     * budget beside page {@code now}, which the first stroke image asked for: on two cores the second
     * page is ready when its first stroke comes. Nothing is decoded ahead for a cursor that never asks
     * for an image. What goes wrong there is reported when a stroke asks for that page.
     */
    private void decodeAhead(int now) {
        if (closed || aheadStarted) return;
        aheadStarted = true;
        long planned = (long) pages.get(now).width() * pages.get(now).height();
        for (int id : ahead.keySet()) if (id != now) planned += (long) pages.get(id).width() * pages.get(id).height();
        for (AtlasPage page : pages.values()) {
            if (page.lastUse() < 0 || page.id() == now || ahead.containsKey(page.id())) continue;
            long px = (long) page.width() * page.height();
            if (!ahead.isEmpty() && planned + px > budgetPixels) break;
            planned += px;
            if (decoder == null) decoder = decoderThread();
            ahead.put(page.id(), decoder.submit(() -> ImageFiles.read(page.file())));
        }
        if (decoder != null) decoder.shutdown();
    }

    @Override public synchronized RgbaImage read(Stroke stroke) {
        AtlasPage page = pages.get(stroke.atlasPage());
        if (page == null) throw new BadInputException(null, "stroke " + stroke.id() + ": atlas " + stroke.atlasPage() + " is not declared");
        if (!aheadStarted) decodeAhead(page.id());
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
        for (java.util.concurrent.Future<RgbaImage> f : ahead.values()) f.cancel(true);
        ahead.clear();
        decoded.clear();
        heldPixels = 0;
    }

    /** How many times a page was decoded; tests use it to see pages are not decoded again and again. */
    synchronized int decodes() { return decodes; }

    synchronized int pagesHeld() { return decoded.size(); }

    private RgbaImage decode(AtlasPage page) {
        java.util.concurrent.Future<RgbaImage> early = ahead.remove(page.id());
        RgbaImage image = early != null ? await(early, page) : ImageFiles.read(page.file());
        decodes++;
        if (image.width() != page.width() || image.height() != page.height())
            throw new BadInputException(page.file(), "atlas page changed while reading: now " + image.width() + "x" + image.height()
                    + ", was " + page.width() + "x" + page.height());
        return image;
    }

    private static RgbaImage await(java.util.concurrent.Future<RgbaImage> f, AtlasPage page) {
        try {
            return f.get();
        } catch (java.util.concurrent.ExecutionException e) {
            if (e.getCause() instanceof RuntimeException r) throw r;
            throw new IllegalStateException(e.getCause());
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            return ImageFiles.read(page.file());
        } catch (java.util.concurrent.CancellationException e) {
            return ImageFiles.read(page.file());
        }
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
