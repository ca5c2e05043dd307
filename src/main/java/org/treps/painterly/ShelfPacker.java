package org.treps.painterly;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.Comparator;
import java.util.List;

/**
 * Packs stroke rectangles into atlas pages with the shelf algorithm: rectangles sorted by height fill
 * rows left to right, a new row opens under the last, a new page when the page is full. Sorting first
 * keeps rows even, so a page holds far more than packing in paint order would.
 */
final class ShelfPacker {
    /** Transparent pixels between neighbours, so a filter that reads one pixel beyond a stroke sees nothing. */
    static final int GAP = 1;

    /** Where rectangle i went: its page and top-left corner there; and the size of each page. */
    record Layout(int[] page, int[] x, int[] y, List<int[]> pageSizes) {
        int pages() { return pageSizes.size(); }
    }

    private ShelfPacker() {}

    /** Packs rectangles {@code widths[i] x heights[i]} into pages of at most {@code side x side} (a rectangle larger than that gets a page of its own size). */
    static Layout pack(int[] widths, int[] heights, int side) {
        int n = widths.length;
        Integer[] order = new Integer[n];
        for (int i = 0; i < n; i++) order[i] = i;
        Arrays.sort(order, Comparator.<Integer>comparingInt(i -> -heights[i]).thenComparingInt(i -> -widths[i]).thenComparingInt(i -> i));
        int[] page = new int[n], px = new int[n], py = new int[n];
        List<int[]> sizes = new ArrayList<>();
        int current = -1, shelfY = 0, shelfX = 0, shelfHeight = 0, usedW = 0, pageW = 0, pageH = 0;
        for (int i : order) {
            int w = widths[i], h = heights[i];
            boolean fitsRow = current >= 0 && shelfX + w <= pageW && shelfY + h <= pageH;
            if (!fitsRow && current >= 0) {
                int nextY = shelfY + shelfHeight + GAP;
                if (w <= pageW && nextY + h <= pageH) {
                    shelfY = nextY;
                    shelfX = 0;
                    shelfHeight = 0;
                    fitsRow = true;
                }
            }
            if (!fitsRow) {
                if (current >= 0) sizes.set(current, new int[] {usedW, shelfY + shelfHeight});
                current++;
                pageW = Math.max(side, w);
                pageH = Math.max(side, h);
                sizes.add(new int[] {pageW, pageH});
                shelfX = shelfY = shelfHeight = usedW = 0;
            }
            page[i] = current;
            px[i] = shelfX;
            py[i] = shelfY;
            shelfX += w + GAP;
            shelfHeight = Math.max(shelfHeight, h);
            usedW = Math.max(usedW, px[i] + w);
        }
        // pages shrink to what they use: the last one is usually far from full
        if (current >= 0) sizes.set(current, new int[] {usedW, shelfY + shelfHeight});
        return new Layout(page, px, py, sizes);
    }
}
