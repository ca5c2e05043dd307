package org.treps.painterly;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;

/** Atlas packing: every rectangle inside its page, none overlapping (gap included), pages used densely. */
class ShelfPackerTest {
    @Test void packsRandomRectanglesWithoutOverlap() {
        SplittableRandom random = new SplittableRandom(11);
        int n = 3000, side = 512;
        int[] w = new int[n], h = new int[n];
        long area = 0;
        for (int i = 0; i < n; i++) {
            w[i] = 1 + random.nextInt(60);
            h[i] = 1 + random.nextInt(random.nextBoolean() ? 8 : 90);
            area += (long) w[i] * h[i];
        }
        ShelfPacker.Layout layout = ShelfPacker.pack(w, h, side);
        int pages = layout.pages();
        // naive reference: paint each rectangle plus its gap into a per-page ownership grid; a clash is an overlap
        int[][] owner = new int[pages][side * side];
        for (int[] page : owner) java.util.Arrays.fill(page, -1);
        for (int i = 0; i < n; i++) {
            int p = layout.page()[i];
            int[] size = layout.pageSizes().get(p);
            assertThat(layout.x()[i]).isGreaterThanOrEqualTo(0);
            assertThat(layout.y()[i]).isGreaterThanOrEqualTo(0);
            assertThat(layout.x()[i] + w[i]).isLessThanOrEqualTo(size[0]);
            assertThat(layout.y()[i] + h[i]).isLessThanOrEqualTo(size[1]);
            for (int y = layout.y()[i]; y < Math.min(side, layout.y()[i] + h[i] + ShelfPacker.GAP); y++)
                for (int x = layout.x()[i]; x < Math.min(side, layout.x()[i] + w[i] + ShelfPacker.GAP); x++) {
                    assertThat(owner[p][y * side + x]).as("rectangles %d and %d overlap", owner[p][y * side + x], i).isEqualTo(-1);
                    owner[p][y * side + x] = i;
                }
        }
        for (int[] size : layout.pageSizes()) assertThat(size[0]).isLessThanOrEqualTo(side);
        // sorting by height keeps shelves even: at least 70% of the full pages' area is used
        assertThat((double) area / ((long) pages * side * side)).isGreaterThan(0.7 * (pages - 1) / pages);
    }

    @Test void aRectangleWiderThanAPageWidensItsPage() {
        ShelfPacker.Layout layout = ShelfPacker.pack(new int[] {10, 300, 20}, new int[] {10, 200, 20}, 128);
        assertThat(layout.pages()).isEqualTo(2);
        assertThat(layout.page()[1]).isZero();
        assertThat(layout.pageSizes().get(0)).containsExactly(300, 200);
        assertThat(layout.page()[0]).isEqualTo(1);
        assertThat(layout.page()[2]).isEqualTo(1);
    }

    @Test void lastPageShrinksToWhatItUses() {
        ShelfPacker.Layout layout = ShelfPacker.pack(new int[] {30, 20}, new int[] {10, 5}, 2048);
        assertThat(layout.pages()).isEqualTo(1);
        assertThat(layout.pageSizes().get(0)).containsExactly(30 + ShelfPacker.GAP + 20, 10);
    }
}
