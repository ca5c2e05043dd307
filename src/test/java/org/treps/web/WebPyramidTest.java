package org.treps.web;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import org.junit.jupiter.api.Test;

/**
 * The layout of a large canvas's levels and tiles, at sizes no test exports: a 16k x 16k painting goes as a 512
 * overview and five levels whose tiles fit the browser's textures, cover each level once, and overlap by the margin.
 */
class WebPyramidTest {
    @Test void aSixteenKPaintingGoesAsA512OverviewAndFiveLevelsOfTilesWithinTheTextureLimit() {
        int s = 16384;
        assertThat(WebPyramid.applies(s, s)).isTrue();
        assertThat(WebPyramid.overviewFactor(s, s)).as("512 a side").isEqualTo(32);
        List<WebPyramid.Level> levels = WebPyramid.levels(s, s);
        assertThat(levels).extracting(WebPyramid.Level::factor).containsExactly(1, 2, 4, 8, 16);
        assertThat(levels).extracting(l -> l.tiles().size()).containsExactly(81, 25, 9, 1, 1);
        int scripts = 0;
        for (WebPyramid.Level l : levels) {
            assertThat(l.width()).isEqualTo(s / l.factor());
            long covered = 0;
            for (WebPyramid.Tile t : l.tiles()) {
                assertThat(t.x1() - t.x0()).as(t.id() + " width").isLessThanOrEqualTo(WebPyramid.TILE_SIDE);
                assertThat(t.y1() - t.y0()).as(t.id() + " height").isLessThanOrEqualTo(WebPyramid.TILE_SIDE);
                int[] in = t.inner();
                // the margin on every side that has a neighbour, none past the level's edge
                assertThat(t.x0()).isEqualTo(Math.max(0, in[0] - WebPyramid.TILE_MARGIN));
                assertThat(t.x1()).isEqualTo(Math.min(l.width(), in[2] + WebPyramid.TILE_MARGIN));
                assertThat(t.y0()).isEqualTo(Math.max(0, in[1] - WebPyramid.TILE_MARGIN));
                assertThat(t.y1()).isEqualTo(Math.min(l.height(), in[3] + WebPyramid.TILE_MARGIN));
                covered += (long) (in[2] - in[0]) * (in[3] - in[1]);
                scripts++;
            }
            // the inner parts tile the level: their areas add up to it (they are a grid of the same cuts)
            assertThat(covered).as("level " + l.factor()).isEqualTo((long) l.width() * l.height());
        }
        assertThat(scripts).isEqualTo(117);
        assertThat(levels.get(0).tiles().get(10).id()).isEqualTo("f1-1-1");
        assertThat(levels.get(0).tiles().get(10).script()).isEqualTo("tiles/f1-1-1.js");
    }

    @Test void longAndOddSizesKeepPartBlocksAndCanvasesUpTo2048GoWhole() {
        assertThat(WebPyramid.applies(2048, 2048)).isFalse();
        assertThat(WebPyramid.applies(2049, 10)).isTrue();
        assertThat(WebPyramid.overviewFactor(2100, 24)).isEqualTo(8);
        assertThat(WebPyramid.levels(2100, 24)).extracting(WebPyramid.Level::width).containsExactly(2100, 1050, 525);
        assertThat(WebPyramid.levels(16385, 3)).extracting(WebPyramid.Level::width).containsExactly(16385, 8193, 4097, 2049, 1025, 513);
        assertThat(WebPyramid.cuts(7900)).containsExactly(0, 1975, 3950, 5925, 7900);
        assertThat(WebPyramid.tileCount(2048)).isEqualTo(1);
        assertThat(WebPyramid.tileCount(2049)).isEqualTo(2);
    }
}
