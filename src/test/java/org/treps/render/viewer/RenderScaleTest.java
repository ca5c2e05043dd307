package org.treps.render.viewer;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.ArrayList;
import java.util.List;
import java.util.function.DoubleToLongFunction;
import org.junit.jupiter.api.Test;

/** The render scale's decisions on made-up frame times: a cost model of fixed work plus work per pixel. */
class RenderScaleTest {
    private static final long MS = 1_000_000;

    /** A frame that costs {@code fixedMs} whatever its size plus {@code fullMs} at full size, per pixel. */
    private static DoubleToLongFunction cost(double fixedMs, double fullMs) {
        return s -> Math.round((fixedMs + fullMs * s * s) * MS);
    }

    /** The scales of {@code frames} frames drawn one after another under {@code cost}. */
    private static List<Double> run(RenderScale r, DoubleToLongFunction cost, int frames) {
        List<Double> scales = new ArrayList<>();
        for (int i = 0; i < frames; i++) scales.add(r.frameTook(cost.applyAsLong(r.scale())));
        return scales;
    }

    @Test void startsAtFullSize() {
        assertThat(new RenderScale(30).scale()).isEqualTo(1.0);
    }

    @Test void lateFramesShrinkTheScaleUntilTheyFitTheBudget() {
        RenderScale r = new RenderScale(30);
        DoubleToLongFunction cost = cost(5, 90);   // 95 ms at full size: three times too slow
        List<Double> scales = run(r, cost, 120);
        double settled = scales.get(scales.size() - 1);
        assertThat(settled).isLessThan(1.0);
        assertThat(cost.applyAsLong(settled)).isLessThanOrEqualTo(1_000_000_000L / 30);
        // and no smaller than it must be: one step up would not fit the aim
        assertThat(cost.applyAsLong(settled + RenderScale.STEP)).isGreaterThan((long) (RenderScale.AIM * 1e9 / 30));
    }

    @Test void quickFramesClimbToTheLargestScaleThatKeepsTime() {
        RenderScale r = new RenderScale(30, 0.4);
        DoubleToLongFunction cost = cost(0, 60);   // all per pixel: 60 ms at full size
        run(r, cost(0, 400), 30);
        assertThat(r.scale()).isEqualTo(0.4);
        List<Double> scales = run(r, cost, 200);
        double settled = scales.get(scales.size() - 1);
        assertThat(settled).isEqualTo(0.65);   // 25.4 ms; 0.7 would be 29.4 ms, over 85 % of 33.3
        assertThat(scales.subList(100, 200)).containsOnly(settled);
    }

    @Test void aSettledScaleStaysPut() {
        RenderScale r = new RenderScale(30);
        DoubleToLongFunction cost = cost(5, 90);
        run(r, cost, 60);
        List<Double> later = run(r, cost, 300);
        assertThat(later).containsOnly(later.get(0));
    }

    @Test void quickFramesClimbBackToFullSize() {
        RenderScale r = new RenderScale(30);
        run(r, cost(5, 200), 60);
        assertThat(r.scale()).isEqualTo(RenderScale.MIN);   // 200 ms frames: it can only go as low as it may
        run(r, cost(1, 10), 200);   // the load went away
        assertThat(r.scale()).isEqualTo(1.0);
    }

    @Test void neverBelowTheSmallestScale() {
        RenderScale r = new RenderScale(30, 0.5);
        run(r, cost(100, 1000), 100);
        assertThat(r.scale()).isEqualTo(0.5);
    }

    @Test void oneStallMovesNothing() {
        RenderScale r = new RenderScale(30);
        for (int i = 0; i < 60; i++) r.frameTook(i % 13 == 5 ? 400 * MS : 25 * MS);
        assertThat(r.scale()).isEqualTo(1.0);
    }

    @Test void framesJustOverTheBudgetStepDownALittle() {
        RenderScale r = new RenderScale(30);
        for (int i = 0; i < RenderScale.WINDOW; i++) r.frameTook(34 * MS);
        // 34 ms at full size: 0.9 costs 0.81 of it, 27.5 ms, within the aim of 85 % of 33.3 ms; 0.95 would not be
        assertThat(r.scale()).isEqualTo(0.9);
    }

    @Test void framesAtTheBudgetAreNotLate() {
        RenderScale r = new RenderScale(30);
        for (int i = 0; i < 5 * RenderScale.WINDOW; i++) r.frameTook(33 * MS);
        assertThat(r.scale()).isEqualTo(1.0);
    }

    @Test void scalesStayOnTheGrid() {
        RenderScale r = new RenderScale(30);
        for (double s : run(r, cost(3, 70), 200)) {
            double steps = s / RenderScale.STEP;
            assertThat(Math.abs(steps - Math.round(steps))).isLessThan(1e-9);
        }
    }

    @Test void refusesNonsense() {
        assertThatThrownBy(() -> new RenderScale(0)).hasMessageContaining("frame rate");
        assertThatThrownBy(() -> new RenderScale(30, 1.5)).hasMessageContaining("smallest scale");
    }
}
