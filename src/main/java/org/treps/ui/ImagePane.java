package org.treps.ui;

import java.awt.Color;
import java.awt.Dimension;
import java.awt.FontMetrics;
import java.awt.Graphics;
import java.awt.Graphics2D;
import java.awt.Point;
import java.awt.RenderingHints;
import java.awt.event.MouseAdapter;
import java.awt.event.MouseEvent;
import java.awt.event.MouseWheelEvent;
import java.awt.image.BufferedImage;
import java.util.EnumMap;
import java.util.Map;
import javax.swing.JComponent;

/**
 * Shows one of the tab's pictures (colour, height, normal, lit). Zoom to fit or 1:1, the wheel
 * zooms around the cursor, dragging pans. Pictures are replaced whole, so a live build can swap
 * the height preview while the designer is panning.
 */
final class ImagePane extends JComponent {
    private final Map<PreviewMode, BufferedImage> images = new EnumMap<>(PreviewMode.class);
    private PreviewMode mode = PreviewMode.COLOUR;
    private boolean fit = true;
    private double zoom = 1;
    private double offsetX, offsetY;
    private Point dragFrom;

    ImagePane() {
        setName("imagePane");
        setPreferredSize(new Dimension(640, 480));
        setOpaque(true);
        MouseAdapter mouse = new MouseAdapter() {
            @Override public void mousePressed(MouseEvent e) { dragFrom = e.getPoint(); }
            @Override public void mouseReleased(MouseEvent e) { dragFrom = null; }
            @Override public void mouseDragged(MouseEvent e) {
                if (dragFrom == null) return;
                freezeFit();
                offsetX += e.getX() - dragFrom.x;
                offsetY += e.getY() - dragFrom.y;
                dragFrom = e.getPoint();
                repaint();
            }
            @Override public void mouseWheelMoved(MouseWheelEvent e) {
                freezeFit();
                double factor = Math.pow(1.15, -e.getPreciseWheelRotation());
                zoomAround(e.getX(), e.getY(), factor);
            }
        };
        addMouseListener(mouse);
        addMouseMotionListener(mouse);
        addMouseWheelListener(mouse);
    }

    void setImage(PreviewMode which, BufferedImage image) {
        if (image == null) images.remove(which);
        else images.put(which, image);
        if (which == mode) repaint();
    }

    BufferedImage image(PreviewMode which) { return images.get(which); }

    PreviewMode mode() { return mode; }

    void setMode(PreviewMode mode) {
        this.mode = mode;
        repaint();
    }

    void zoomToFit() {
        fit = true;
        repaint();
    }

    /** One image pixel per screen pixel, centred. */
    void actualSize() {
        BufferedImage img = images.get(mode);
        fit = false;
        zoom = 1;
        if (img != null) {
            offsetX = (getWidth() - img.getWidth()) / 2.0;
            offsetY = (getHeight() - img.getHeight()) / 2.0;
        }
        repaint();
    }

    /** Where the picture's top-left corner is drawn, in pane pixels. */
    Point origin() {
        BufferedImage img = images.get(mode);
        if (img == null) return new Point();
        double s = zoom();
        double x = fit ? (getWidth() - img.getWidth() * s) / 2 : offsetX;
        double y = fit ? (getHeight() - img.getHeight() * s) / 2 : offsetY;
        return new Point((int) Math.round(x), (int) Math.round(y));
    }

    double zoom() {
        BufferedImage img = images.get(mode);
        return fit && img != null ? fitScale(img) : zoom;
    }

    private void zoomAround(int x, int y, double factor) {
        double next = Math.max(0.02, Math.min(32, zoom * factor));
        double k = next / zoom;
        offsetX = x - (x - offsetX) * k;
        offsetY = y - (y - offsetY) * k;
        zoom = next;
        repaint();
    }

    /** Turns the current fitted view into a fixed zoom and offset, so panning starts from what is shown. */
    private void freezeFit() {
        if (!fit) return;
        BufferedImage img = images.get(mode);
        fit = false;
        if (img == null) return;
        zoom = fitScale(img);
        offsetX = (getWidth() - img.getWidth() * zoom) / 2;
        offsetY = (getHeight() - img.getHeight() * zoom) / 2;
    }

    private double fitScale(BufferedImage img) {
        return Math.min(Math.max(1, getWidth()) / (double) img.getWidth(), Math.max(1, getHeight()) / (double) img.getHeight());
    }

    @Override protected void paintComponent(Graphics g) {
        Graphics2D g2 = (Graphics2D) g.create();
        g2.setColor(new Color(0x3c3f41));
        g2.fillRect(0, 0, getWidth(), getHeight());
        BufferedImage img = images.get(mode);
        if (img == null) {
            g2.setColor(Color.LIGHT_GRAY);
            String text = mode == PreviewMode.COLOUR ? "Open a painting (File menu) to start"
                    : "No " + mode.label.toLowerCase() + " map yet: press Build";
            FontMetrics fm = g2.getFontMetrics();
            g2.drawString(text, (getWidth() - fm.stringWidth(text)) / 2, getHeight() / 2);
        } else {
            double s = zoom();
            Point o = origin();
            g2.setRenderingHint(RenderingHints.KEY_INTERPOLATION,
                    s < 1 ? RenderingHints.VALUE_INTERPOLATION_BILINEAR : RenderingHints.VALUE_INTERPOLATION_NEAREST_NEIGHBOR);
            g2.drawImage(img, o.x, o.y,
                    (int) Math.round(img.getWidth() * s), (int) Math.round(img.getHeight() * s), null);
        }
        g2.dispose();
    }
}
