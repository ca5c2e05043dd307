package org.treps.ui;

import java.awt.BorderLayout;
import java.awt.Component;
import java.awt.event.MouseEvent;
import java.util.EventObject;
import java.util.Locale;
import javax.swing.AbstractCellEditor;
import javax.swing.JCheckBox;
import javax.swing.JComboBox;
import javax.swing.JComponent;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JSpinner;
import javax.swing.JTree;
import javax.swing.SpinnerNumberModel;
import javax.swing.tree.DefaultMutableTreeNode;
import javax.swing.tree.TreeCellEditor;
import org.treps.filters.Param;

/**
 * Edits one parameter row in place with the control its description calls for: a spinner bounded
 * by the range for numbers, a combo box of the choices for an enum, a check box for a flag. Nothing
 * outside the range can be entered, so there is no free text to get wrong.
 */
final class ParamEditor extends AbstractCellEditor implements TreeCellEditor {
    private JComponent control;
    private Param param;

    @Override public Component getTreeCellEditorComponent(JTree tree, Object value, boolean selected, boolean expanded, boolean leaf, int row) {
        FilterNodes.ParamRow p = (FilterNodes.ParamRow) ((DefaultMutableTreeNode) value).getUserObject();
        param = p.param();
        control = control(p.param(), p.value());
        control.setName("paramEditor." + p.param().name());
        JPanel panel = new JPanel(new BorderLayout(6, 0));
        panel.setOpaque(false);
        panel.add(FormLabel.of(p.param().name() + ":", control), BorderLayout.WEST);
        panel.add(control, BorderLayout.CENTER);
        String range = p.param().rangeText();
        panel.setToolTipText(p.param().description() + " (" + range + ")");
        control.setToolTipText(p.param().description() + " (" + range + ")");
        return panel;
    }

    private JComponent control(Param p, Object value) {
        switch (p.kind()) {
            case INT -> {
                JSpinner s = new JSpinner(new SpinnerNumberModel((int) (Integer) value, (int) p.min(), (int) p.max(), 1));
                commitOnValidEdit(s);
                return s;
            }
            case DOUBLE -> {
                double step = niceStep(p.max() - p.min());
                JSpinner s = new JSpinner(new SpinnerNumberModel((double) (Double) value, p.min(), p.max(), step));
                s.setEditor(new JSpinner.NumberEditor(s, "0.###"));
                commitOnValidEdit(s);
                return s;
            }
            case BOOLEAN -> {
                JCheckBox b = new JCheckBox("", (Boolean) value);
                b.setOpaque(false);
                b.addActionListener(e -> stopCellEditing());
                return b;
            }
            default -> {
                JComboBox<String> c = new JComboBox<>(p.choices().toArray(new String[0]));
                c.setSelectedItem(((Enum<?>) value).name().toLowerCase(Locale.ROOT));
                // a choice is complete as soon as it is picked
                c.addActionListener(e -> { if (c.isShowing()) stopCellEditing(); });
                return c;
            }
        }
    }

    /** Out-of-range text is refused by the spinner's formatter; valid text is taken at once. */
    private static void commitOnValidEdit(JSpinner s) {
        JSpinner.DefaultEditor ed = (JSpinner.DefaultEditor) s.getEditor();
        javax.swing.text.DefaultFormatter f = (javax.swing.text.DefaultFormatter) ed.getTextField().getFormatter();
        f.setCommitsOnValidEdit(true);
        f.setAllowsInvalid(false);
        ed.getTextField().addActionListener(e -> {});
    }

    static double niceStep(double span) {
        double raw = span / 100;
        double p = Math.pow(10, Math.floor(Math.log10(raw)));
        return raw / p >= 5 ? 5 * p : raw / p >= 2 ? 2 * p : p;
    }

    /** The new value, of the parameter's own type. */
    @Override public Object getCellEditorValue() {
        if (control instanceof JSpinner s) {
            Number n = (Number) s.getValue();
            return param.kind() == Param.Kind.INT ? (Object) n.intValue() : (Object) n.doubleValue();
        }
        if (control instanceof JCheckBox b) return b.isSelected();
        return param.parse((String) ((JComboBox<?>) control).getSelectedItem());
    }

    /** Parameter rows only; a double click or F2 starts editing. */
    @Override public boolean isCellEditable(EventObject e) {
        if (e instanceof MouseEvent m) {
            if (m.getClickCount() < 2 || !(m.getSource() instanceof JTree tree)) return false;
            var path = tree.getPathForLocation(m.getX(), m.getY());
            return path != null && ((DefaultMutableTreeNode) path.getLastPathComponent()).getUserObject() instanceof FilterNodes.ParamRow;
        }
        return true;
    }
}
