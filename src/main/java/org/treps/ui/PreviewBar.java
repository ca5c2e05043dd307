package org.treps.ui;

import java.util.ArrayList;
import java.util.List;
import java.util.function.Consumer;
import javax.swing.ButtonGroup;
import javax.swing.JButton;
import javax.swing.JToggleButton;
import javax.swing.JToolBar;

/**
 * The row above a tab's image that picks what it shows (Colour, Height, Normal, Lit), switches the Lit preview's
 * shadows and zooms the image. It holds the Shadows setting; the tab hears of each press. On the event thread only.
 */
final class PreviewBar {
    private final JToolBar bar = new JToolBar();
    private final List<JToggleButton> modeButtons = new ArrayList<>();
    private final JToggleButton shadows = new JToggleButton("Shadows", true);

    /**
     * @param showMode  runs when a mode's button is pressed
     * @param onShadows runs after the Shadows button changed
     */
    PreviewBar(ImagePane image, Consumer<PreviewMode> showMode, Runnable onShadows) {
        bar.setFloatable(false);
        bar.setName("previewBar");
        ButtonGroup modes = new ButtonGroup();
        for (PreviewMode m : PreviewMode.values()) {
            JToggleButton b = new JToggleButton(m.label, m == PreviewMode.COLOUR);
            b.setName("preview" + m.label);
            b.setToolTipText(m.tooltip);
            b.addActionListener(e -> showMode.accept(m));
            modes.add(b);
            modeButtons.add(b);
            bar.add(b);
        }
        shadows.setName("previewShadows");
        shadows.setToolTipText("Cast shadows and ambient occlusion from the height map in the lit preview");
        shadows.addActionListener(e -> onShadows.run());
        bar.add(shadows);
        bar.addSeparator();
        JButton fit = new JButton("Fit");
        fit.setName("zoomFit");
        fit.setToolTipText("Zoom so the whole picture fits (Ctrl+0)");
        fit.addActionListener(e -> image.zoomToFit());
        JButton one = new JButton("1:1");
        one.setName("zoomActual");
        one.getAccessibleContext().setAccessibleName("Actual size");
        one.setToolTipText("One picture pixel per screen pixel (Ctrl+Shift+0); drag to pan, wheel to zoom");
        one.addActionListener(e -> image.actualSize());
        bar.add(fit);
        bar.add(one);
    }

    JToolBar bar() { return bar; }

    /** Shows {@code m}'s button pressed, whoever chose the mode (a menu, a key, a build). */
    void select(PreviewMode m) { modeButtons.get(m.ordinal()).setSelected(true); }

    /** Whether the Lit preview casts the relief's shadows. */
    boolean shadows() { return shadows.isSelected(); }
}
