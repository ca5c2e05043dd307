package org.treps.ui;

import java.awt.BorderLayout;
import java.awt.Color;
import java.awt.Dimension;
import java.awt.FlowLayout;
import javax.swing.BorderFactory;
import javax.swing.JButton;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JProgressBar;

/**
 * A tab's bottom line: painting size and strokes, load time, the last build's timings, the last
 * error in plain words, and while a build runs its progress, ETA and a Cancel button.
 */
final class StatusBar extends JPanel {
    private final JLabel painting = label("paintingInfo");
    private final JLabel timings = label("timings");
    private final JLabel error = label("lastError");
    private final JProgressBar progress = new JProgressBar();
    private final JButton cancel = new JButton("Cancel");

    StatusBar() {
        super(new BorderLayout());
        setName("statusBar");
        setBorder(BorderFactory.createEmptyBorder(2, 6, 2, 6));
        JPanel left = new JPanel(new FlowLayout(FlowLayout.LEFT, 12, 0));
        left.add(painting);
        left.add(timings);
        left.add(error);
        error.setForeground(new Color(0xc0392b));
        JPanel right = new JPanel(new FlowLayout(FlowLayout.RIGHT, 6, 0));
        progress.setName("buildProgress");
        progress.setStringPainted(true);
        progress.setPreferredSize(new Dimension(320, progress.getPreferredSize().height));
        progress.setVisible(false);
        cancel.setName("cancelBuild");
        cancel.setToolTipText("Stop the build; the previous maps stay");
        cancel.setVisible(false);
        right.add(progress);
        right.add(cancel);
        add(left, BorderLayout.CENTER);
        add(right, BorderLayout.EAST);
    }

    private static JLabel label(String name) {
        JLabel l = new JLabel(" ");
        l.setName(name);
        return l;
    }

    void painting(String text) { painting.setText(text); }

    void timings(String text) {
        timings.setText(text.length() > 140 ? text.substring(0, 137) + "..." : text);
    }

    void timingsTooltip(String html) { timings.setToolTipText(html); }

    void error(String text) {
        error.setText(text == null ? " " : firstLine(text));
        error.setToolTipText(text);
    }

    JButton cancelButton() { return cancel; }

    /** Shows the bar (done of total strokes) with an ETA; {@code total <= 0} means not known yet. */
    void progress(long done, long total, double etaSeconds) {
        progress.setVisible(true);
        cancel.setVisible(true);
        if (total > 0) {
            progress.setIndeterminate(false);
            progress.setMaximum(1000);
            progress.setValue((int) (1000 * Math.min(1, done / (double) total)));
            String eta = Double.isFinite(etaSeconds) && done > 0 ? String.format("  ETA %.0f s", etaSeconds) : "";
            progress.setString(done + " / " + total + " strokes" + eta);
        } else {
            progress.setIndeterminate(true);
            progress.setString("building...");
        }
    }

    void progressDone() {
        progress.setVisible(false);
        cancel.setVisible(false);
    }

    boolean building() { return progress.isVisible(); }

    String progressText() { return progress.getString(); }

    private static String firstLine(String s) {
        String flat = s.replace('\n', ' ').trim();
        return flat.length() > 120 ? flat.substring(0, 117) + "..." : flat;
    }
}
