package org.treps.model;

import java.util.List;

/** Where a stroke's pixels come from: an atlas page on disk (io) or pages held in memory. */
@FunctionalInterface
public interface StrokeImageSource {
    /** The stroke's width x height pixels cut from its atlas page; a fresh image the caller owns. */
    RgbaImage read(Stroke stroke);

    /** Pages already in memory, indexed by atlas page number. */
    static StrokeImageSource inMemory(List<RgbaImage> pages) {
        List<RgbaImage> copy = List.copyOf(pages);
        return stroke -> crop(copy.get(stroke.atlasPage()), stroke.sourceX(), stroke.sourceY(), stroke.width(), stroke.height());
    }

    static RgbaImage crop(RgbaImage page, int sx, int sy, int w, int h) {
        if (sx < 0 || sy < 0 || sx + w > page.width() || sy + h > page.height())
            throw new IllegalArgumentException("rectangle " + sx + "," + sy + " " + w + "x" + h
                    + " lies outside the " + page.width() + "x" + page.height() + " page");
        int[] out = new int[w * h];
        int[] src = page.pixels();
        for (int row = 0; row < h; row++)
            System.arraycopy(src, (sy + row) * page.width() + sx, out, row * w, w);
        return new RgbaImage(w, h, out);
    }
}
