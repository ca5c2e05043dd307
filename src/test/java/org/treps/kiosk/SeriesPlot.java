package org.treps.kiosk;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Path;
import java.util.Locale;
import javax.imageio.ImageIO;

/** A plain line chart of one measured series over time, with its fitted trend line, for docs/performance.md. */
final class SeriesPlot {
    private SeriesPlot() {}

    /**
     * @param minutes  sample times
     * @param values   sample values
     * @param fitFrom  index of the first sample the trend was fitted to (after the warm-up)
     * @param slope    fitted slope in value units per minute, and {@code intercept} at minute 0
     */
    static void write(Path png, String title, String unit, double[] minutes, double[] values, int fitFrom, double slope, double intercept)
            throws IOException {
        int w = 640, h = 300, left = 70, right = 20, top = 34, bottom = 40;
        BufferedImage img = new BufferedImage(w, h, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = img.createGraphics();
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        g.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
        g.setColor(Color.WHITE);
        g.fillRect(0, 0, w, h);
        double tMax = Math.max(1e-9, minutes[minutes.length - 1]);
        double lo = Double.MAX_VALUE, hi = -Double.MAX_VALUE;
        for (double v : values) {
            lo = Math.min(lo, v);
            hi = Math.max(hi, v);
        }
        // the axis starts at zero unless the values sit far from it, so a flat series looks flat
        lo = lo > 0 && lo < 0.5 * hi ? 0 : lo - 0.1 * Math.max(1e-9, hi - lo);
        hi = hi + 0.1 * Math.max(Math.abs(hi) * 0.05, hi - lo);
        double yLo = lo, yHi = hi;
        java.util.function.DoubleUnaryOperator x = t -> left + t / tMax * (w - left - right);
        java.util.function.DoubleUnaryOperator y = v -> h - bottom - (v - yLo) / (yHi - yLo) * (h - top - bottom);
        g.setFont(new Font(Font.SANS_SERIF, Font.PLAIN, 11));
        g.setColor(new Color(0xDDDDDD));
        for (int i = 0; i <= 4; i++) {
            double v = yLo + i * (yHi - yLo) / 4;
            int yy = (int) y.applyAsDouble(v);
            g.setColor(new Color(0xE4E4E4));
            g.drawLine(left, yy, w - right, yy);
            g.setColor(Color.DARK_GRAY);
            g.drawString(String.format(Locale.ROOT, Math.abs(yHi) >= 100 ? "%.0f" : "%.1f", v), 8, yy + 4);
        }
        for (int m = 0; m <= (int) tMax; m += Math.max(1, (int) Math.ceil(tMax / 10))) {
            int xx = (int) x.applyAsDouble(m);
            g.setColor(Color.DARK_GRAY);
            g.drawString(Integer.toString(m), xx - 3, h - bottom + 15);
        }
        g.drawString("minutes", w / 2 - 20, h - 8);
        g.setFont(new Font(Font.SANS_SERIF, Font.BOLD, 13));
        g.drawString(title + " (" + unit + ")", left, 20);
        g.setColor(Color.GRAY);
        g.drawRect(left, top, w - left - right, h - top - bottom);
        if (fitFrom < minutes.length) {
            g.setColor(new Color(0xD04040));
            g.setStroke(new BasicStroke(1.5f, BasicStroke.CAP_BUTT, BasicStroke.JOIN_MITER, 10, new float[] {6, 4}, 0));
            double t0 = minutes[fitFrom];
            g.drawLine((int) x.applyAsDouble(t0), (int) y.applyAsDouble(intercept + slope * t0),
                    (int) x.applyAsDouble(tMax), (int) y.applyAsDouble(intercept + slope * tMax));
        }
        g.setStroke(new BasicStroke(2f));
        g.setColor(new Color(0x2060B0));
        for (int i = 1; i < values.length; i++)
            g.drawLine((int) x.applyAsDouble(minutes[i - 1]), (int) y.applyAsDouble(values[i - 1]),
                    (int) x.applyAsDouble(minutes[i]), (int) y.applyAsDouble(values[i]));
        for (int i = 0; i < values.length; i++)
            g.fillOval((int) x.applyAsDouble(minutes[i]) - 2, (int) y.applyAsDouble(values[i]) - 2, 5, 5);
        g.dispose();
        ImageIO.write(img, "png", png.toFile());
    }
}
