package org.treps.ui;

import java.awt.BorderLayout;
import java.util.Hashtable;
import java.util.List;
import java.util.Locale;
import javax.swing.BorderFactory;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JSlider;
import javax.swing.JSplitPane;

/**
 * The tab's left side: the stroke filter tree with the stroke-alpha slider above the texture filter
 * tree, kept separate as in the seed. Edits go into the tab's undo history; the history's changes
 * come back here to redraw.
 */
final class ChainPanes extends JPanel {
    private final ValueHistory<TabState> history;
    private final FilterTreePane strokes;
    private final FilterTreePane textures;
    private final JSlider alpha = new JSlider(0, 100, 50);
    private final JLabel alphaLabel = new JLabel();
    private final java.util.function.Consumer<String> refused;
    private boolean showing;

    ChainPanes(ValueHistory<TabState> history, java.util.function.Consumer<String> refused) {
        super(new BorderLayout());
        setName("chainPanes");
        this.history = history;
        this.refused = refused;
        strokes = new FilterTreePane(ChainDraft.Side.STROKE, (what, list) -> edit(what, ChainDraft.Side.STROKE, list), refused);
        textures = new FilterTreePane(ChainDraft.Side.TEXTURE, (what, list) -> edit(what, ChainDraft.Side.TEXTURE, list), refused);
        JPanel top = new JPanel(new BorderLayout());
        top.setBorder(BorderFactory.createTitledBorder("Stroke filters (run on every stroke)"));
        top.add(alphaRow(), BorderLayout.NORTH);
        top.add(strokes, BorderLayout.CENTER);
        JPanel bottom = new JPanel(new BorderLayout());
        bottom.setBorder(BorderFactory.createTitledBorder("Texture filters (run on the whole height map)"));
        bottom.add(textures, BorderLayout.CENTER);
        JSplitPane split = new JSplitPane(JSplitPane.VERTICAL_SPLIT, top, bottom);
        split.setResizeWeight(0.55);
        add(split, BorderLayout.CENTER);
        history.onChange(s -> show(s.chain()));
        show(history.value().chain());
    }

    private JPanel alphaRow() {
        alpha.setName("strokeAlpha");
        alphaLabel.setLabelFor(alpha);
        alpha.setToolTipText("How much each stroke adds: low values let many strokes build up, 1 lets the top stroke win");
        alpha.setMajorTickSpacing(25);
        alpha.setPaintTicks(true);
        Hashtable<Integer, JLabel> labels = new Hashtable<>();
        labels.put(0, new JLabel("0"));
        labels.put(50, new JLabel("0.5"));
        labels.put(100, new JLabel("1"));
        alpha.setLabelTable(labels);
        alpha.setPaintLabels(true);
        alpha.addChangeListener(e -> {
            alphaLabel.setText(String.format(Locale.ROOT, "Stroke alpha %.2f", alpha.getValue() / 100.0));
            if (showing || alpha.getValueIsAdjusting()) return;
            double a = alpha.getValue() / 100.0;
            TabState s = history.value();
            if (Math.abs(a - s.chain().strokeAlpha()) > 1e-9)
                history.edit(String.format(Locale.ROOT, "stroke alpha %.2f", a), s.withChain(s.chain().withStrokeAlpha(a)));
        });
        JPanel row = new JPanel(new BorderLayout(6, 0));
        row.add(alphaLabel, BorderLayout.WEST);
        row.add(alpha, BorderLayout.CENTER);
        return row;
    }

    private void edit(String what, ChainDraft.Side side, List<ChainDraft.Entry> list) {
        TabState s = history.value();
        ChainDraft next = s.chain().withSide(side, list);
        String problem = next.problem();
        if (problem != null) {
            refused.accept("Not changed: " + problem);
            show(s.chain());
            return;
        }
        history.edit(what, s.withChain(next));
    }

    private void show(ChainDraft c) {
        showing = true;
        try {
            if (!c.strokes().equals(strokes.entries()) || strokes.tree().getRowCount() == 0) strokes.show(c.strokes());
            if (!c.textures().equals(textures.entries()) || textures.tree().getRowCount() == 0) textures.show(c.textures());
            alpha.setValue((int) Math.round(c.strokeAlpha() * 100));
            alphaLabel.setText(String.format(Locale.ROOT, "Stroke alpha %.2f", c.strokeAlpha()));
        } finally {
            showing = false;
        }
    }

    FilterTreePane strokes() { return strokes; }

    FilterTreePane textures() { return textures; }

    JSlider alphaSlider() { return alpha; }
}
