package org.treps.ui;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Dimension;
import java.awt.Graphics;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import javax.swing.JComponent;
import org.treps.capture.LightSet;

/**
 * The lights of a capture seen from above the canvas: the rim is the horizon, the centre straight up, rings at 30°
 * and 60° elevation; x to the image's right, y to its top, as the LP file has them.
 */
final class HemispherePlot extends JComponent {
    private static final long serialVersionUID = 1L;
    private transient LightSet lights;

    HemispherePlot() {
        setName("capture.lights");
        setPreferredSize(new Dimension(220, 220));
        setToolTipText("Where the lights were: the rim is the canvas plane, the centre straight above it");
    }

    void show(LightSet l) {
        lights = l;
        repaint();
    }

    LightSet lights() { return lights; }

    @Override protected void paintComponent(Graphics g0) {
        Graphics2D g = (Graphics2D) g0.create();
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        int size = Math.min(getWidth(), getHeight()) - 16;
        int cx = getWidth() / 2, cy = getHeight() / 2, r = size / 2;
        g.setColor(getBackground().darker());
        g.setStroke(new BasicStroke(1.5f));
        g.drawOval(cx - r, cy - r, 2 * r, 2 * r);
        g.setStroke(new BasicStroke(0.8f, BasicStroke.CAP_BUTT, BasicStroke.JOIN_MITER, 10, new float[] {3, 3}, 0));
        for (double elev : new double[] {30, 60}) {
            int rr = (int) Math.round(r * Math.cos(Math.toRadians(elev)));
            g.drawOval(cx - rr, cy - rr, 2 * rr, 2 * rr);
        }
        g.drawLine(cx - r, cy, cx + r, cy);
        g.drawLine(cx, cy - r, cx, cy + r);
        if (lights != null) {
            for (int k = 0; k < lights.count(); k++) {
                // the horizontal part of the direction, seen from above: y up the image is up the plot
                int x = cx + (int) Math.round(lights.x(k) * r), y = cy - (int) Math.round(lights.y(k) * r);
                g.setColor(new Color(0xE0A000));
                g.fillOval(x - 4, y - 4, 9, 9);
                g.setColor(Color.DARK_GRAY);
                g.drawOval(x - 4, y - 4, 9, 9);
            }
        }
        g.dispose();
    }
}
