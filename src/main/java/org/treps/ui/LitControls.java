package org.treps.ui;

import java.awt.Color;
import java.util.Locale;
import java.util.function.Consumer;
import javax.swing.JButton;
import javax.swing.JCheckBox;
import javax.swing.JColorChooser;
import javax.swing.JComboBox;
import javax.swing.JLabel;
import javax.swing.JSlider;
import javax.swing.JSpinner;
import javax.swing.JTextField;
import javax.swing.JToolBar;
import javax.swing.SpinnerNumberModel;
import org.treps.compose.BuildOptions;
import org.treps.compose.colour.ColourCanvas;
import org.treps.compose.colour.ColourMix;
import org.treps.render.Lighting;
import org.treps.render.RenderMode;
import org.treps.render.Varnish;

/**
 * The row above the image that says how a tab's Lit preview, and the viewers opened from the tab, light the surface:
 * the inspection mode and its strength, the varnish's gloss and roughness (docs/rendering.md), and which colour they
 * light: the painting's own painting.png, or the strokes' colours composited by alpha or Kubelka-Munk over a ground
 * colour (docs/colour.md). It holds those settings; the tab hears of each change. On the event thread only.
 */
final class LitControls {
    /** The slider's steps: gloss in hundredths (0..1), roughness in hundredths (0.01..1). */
    static final int STEPS = 100;

    private final JToolBar bar = new JToolBar();
    private final JComboBox<RenderMode.Kind> modeBox = new JComboBox<>(RenderMode.Kind.values());
    private final JSpinner amount = new JSpinner(new SpinnerNumberModel(4.0, 0.0, 360.0, 0.5));
    private final JSlider gloss = new JSlider(0, STEPS, 0);
    private final JSlider roughness = new JSlider(1, STEPS, (int) Math.round(Varnish.DEFAULT_ROUGHNESS * STEPS));
    private final JCheckBox composited = new JCheckBox("Composited colour");
    private final JComboBox<ColourMix> mixBox = new JComboBox<>(ColourMix.values());
    private final JTextField ground = new JTextField(hex(ColourCanvas.WHITE), 7);
    private final JButton chooseGround = new JButton("\u2026");
    private final Runnable onLighting;
    private final Runnable onColour;
    private final Consumer<String> error;
    private RenderMode mode = RenderMode.DEFAULT;
    private Varnish varnish = Varnish.NONE;
    private int groundRgb = ColourCanvas.WHITE;

    /**
     * @param onLighting runs after the mode or the varnish changed
     * @param onColour   runs after the colour choice changed (composited on or off, the mix, the ground)
     * @param error      shows a one-line refusal (a ground that is not #RRGGBB)
     */
    LitControls(Runnable onLighting, Runnable onColour, Consumer<String> error) {
        this.onLighting = onLighting;
        this.onColour = onColour;
        this.error = error;
        bar.setFloatable(false);
        bar.setName("litBar");
        modeBox.setName("litMode");
        modeBox.setToolTipText("Inspection mode of the lit preview: default, normals, specular enhancement, diffuse gain, raking light, unsharp normals");
        modeBox.setMaximumSize(modeBox.getPreferredSize());
        modeBox.addActionListener(e -> setMode(mode.withKind((RenderMode.Kind) modeBox.getSelectedItem())));
        amount.setName("litAmount");
        amount.setToolTipText("The mode's strength: specular exponent / 15, diffuse gain, raking azimuth / 45, or unsharp gain");
        ((JSpinner.DefaultEditor) amount.getEditor()).getTextField().setColumns(3);
        amount.setMaximumSize(amount.getPreferredSize());
        amount.addChangeListener(e -> setMode(withAmount(mode, ((Number) amount.getValue()).doubleValue())));
        slider(gloss, "varnishGloss", "Varnish gloss: 0 no coat, 1 freshly varnished (a sharp Fresnel highlight on the smoothed surface)");
        slider(roughness, "varnishRoughness", "Varnish roughness, 0.01 to 1: smaller is a sharper highlight");
        gloss.addChangeListener(e -> setVarnish(varnish.withGloss(gloss.getValue() / (double) STEPS)));
        roughness.addChangeListener(e -> setVarnish(varnish.withRoughness(roughness.getValue() / (double) STEPS)));
        composited.setName("colourComposited");
        composited.setToolTipText("Light the strokes' own colours, composited in paint order, instead of painting.png (previews, viewers, mesh export)");
        composited.addActionListener(e -> onColour.run());
        mixBox.setName("colourMix");
        mixBox.setToolTipText("alpha: over-compositing of sRGB, as paint programs do; km: Kubelka-Munk pigment mixing (blue over yellow gives green)");
        mixBox.setRenderer(new javax.swing.DefaultListCellRenderer() {
            @Override public java.awt.Component getListCellRendererComponent(javax.swing.JList<?> list, Object value, int index, boolean selected, boolean focus) {
                // the CLI's names: --colour-mix alpha|km
                return super.getListCellRendererComponent(list, value instanceof ColourMix m ? m.label : value, index, selected, focus);
            }
        });
        mixBox.setMaximumSize(mixBox.getPreferredSize());
        mixBox.addActionListener(e -> { if (composited.isSelected()) onColour.run(); });
        ground.setName("groundColour");
        ground.setToolTipText("The canvas colour under the strokes, #RRGGBB (white gesso by default)");
        ground.setMaximumSize(ground.getPreferredSize());
        ground.addActionListener(e -> groundTyped());
        ground.addFocusListener(new java.awt.event.FocusAdapter() {
            @Override public void focusLost(java.awt.event.FocusEvent e) { groundTyped(); }
        });
        chooseGround.setName("groundChoose");
        chooseGround.getAccessibleContext().setAccessibleName("Choose the ground colour");
        chooseGround.setToolTipText("Pick the ground colour");
        chooseGround.addActionListener(e -> {
            Color c = JColorChooser.showDialog(bar, "Ground colour", new Color(groundRgb));
            if (c != null) setGround(c.getRGB() & 0xFFFFFF);
        });
        bar.add(FormLabel.of("Lit: ", modeBox));
        bar.add(modeBox);
        bar.add(amount);
        bar.addSeparator();
        bar.add(FormLabel.of("Varnish ", gloss));
        bar.add(gloss);
        bar.add(FormLabel.of(" roughness ", roughness));
        bar.add(roughness);
        bar.addSeparator();
        bar.add(composited);
        bar.add(mixBox);
        bar.add(FormLabel.of(" ground ", ground));
        bar.add(ground);
        bar.add(chooseGround);
    }

    private static void slider(JSlider s, String name, String tooltip) {
        s.setName(name);
        s.setToolTipText(tooltip);
        s.setPreferredSize(new java.awt.Dimension(90, s.getPreferredSize().height));
        s.setMaximumSize(s.getPreferredSize());
    }

    JToolBar bar() { return bar; }

    /** The mode's main parameter: exponent, gain, azimuth or sharpening gain; ignored by default and normals. */
    private static RenderMode withAmount(RenderMode m, double v) {
        return switch (m.kind()) {
            case SPECULAR_ENHANCEMENT -> m.withSpecularEnhancement(m.seDiffuse(), m.seSpecular(), Math.max(1, v * 15));
            case DIFFUSE_GAIN -> m.withGain(v);
            case RAKING -> m.withRaking(m.rakingElevation(), v * 45);
            case UNSHARP -> m.withUnsharp(v, m.unsharpRadius());
            default -> m;
        };
    }

    RenderMode mode() { return mode; }

    void setMode(RenderMode m) {
        if (m.equals(mode)) return;
        mode = m;
        if (modeBox.getSelectedItem() != m.kind()) modeBox.setSelectedItem(m.kind());
        onLighting.run();
    }

    Varnish varnish() { return varnish; }

    void setVarnish(Varnish v) {
        if (v.equals(varnish)) return;
        varnish = v;
        gloss.setValue((int) Math.round(v.gloss() * STEPS));
        roughness.setValue((int) Math.round(v.roughness() * STEPS));
        onLighting.run();
    }

    /** The lighting of the Lit preview and of the viewers opened from the tab. */
    Lighting lighting() { return Lighting.defaults().withMode(mode).withVarnish(varnish); }

    /** The colour choice, or null for painting.png. */
    BuildOptions.Colour colour() {
        return composited.isSelected() ? new BuildOptions.Colour((ColourMix) mixBox.getSelectedItem(), groundRgb) : null;
    }

    int groundRgb() { return groundRgb; }

    void setGround(int rgb) {
        ground.setText(hex(rgb));
        if (rgb == groundRgb) return;
        groundRgb = rgb;
        if (composited.isSelected()) onColour.run();
    }

    private void groundTyped() {
        String text = ground.getText().trim();
        String digits = text.startsWith("#") ? text.substring(1) : text;
        if (!digits.matches("[0-9a-fA-F]{6}")) {
            error.accept("The ground colour must be #RRGGBB, was '" + text + "'; it stays " + hex(groundRgb));
            ground.setText(hex(groundRgb));
            return;
        }
        setGround(Integer.parseInt(digits, 16));
    }

    static String hex(int rgb) { return String.format(Locale.ROOT, "#%06X", rgb & 0xFFFFFF); }
}
