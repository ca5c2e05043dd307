package org.treps.ui;

import java.awt.GridBagConstraints;
import java.awt.GridBagLayout;
import java.awt.Insets;
import java.util.ArrayList;
import java.util.List;
import java.util.function.Consumer;
import javax.swing.JCheckBox;
import javax.swing.JComboBox;
import javax.swing.JComponent;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JSpinner;
import javax.swing.SpinnerNumberModel;
import org.treps.model.BadInputException;
import org.treps.model.CameraSetting;
import org.treps.model.CameraSettings;

/**
 * One control per {@link CameraSettings#SETTINGS} entry, in that order, bounded by the range the setting
 * describes; its tooltip is the setting's documentation. Every change makes a new settings value and hands it
 * on at once.
 */
final class CameraSettingsForm extends JPanel {
    /** Spinners need a finite top; an open-ended count (the tracking size) stops here. */
    private static final int LARGEST_INT = 480;
    private final List<JComponent> controls = new ArrayList<>();
    private final Consumer<CameraSettings> onChange;
    private final Consumer<String> onRefused;
    private CameraSettings value;
    private boolean showing;

    CameraSettingsForm(CameraSettings initial, Consumer<CameraSettings> onChange, Consumer<String> onRefused) {
        super(new GridBagLayout());
        setName("cameraSettingsForm");
        this.value = initial;
        this.onChange = onChange;
        this.onRefused = onRefused;
        GridBagConstraints c = new GridBagConstraints();
        c.insets = new Insets(2, 4, 2, 4);
        c.anchor = GridBagConstraints.WEST;
        for (CameraSetting<?> s : CameraSettings.SETTINGS) {
            c.gridy = s.index();
            c.gridx = 0;
            c.fill = GridBagConstraints.NONE;
            String label = s.what().substring(0, 1).toUpperCase() + s.what().substring(1) + (s.unit().isEmpty() ? "" : " (" + s.unit() + ")");
            JComponent control = control(s);
            add(FormLabel.of(label, control), c);
            control.setName("camera." + s.name());
            if (!s.doc().isEmpty()) control.setToolTipText(s.doc());
            controls.add(control);
            c.gridx = 1;
            c.fill = GridBagConstraints.HORIZONTAL;
            c.weightx = 1;
            add(control, c);
            c.weightx = 0;
        }
    }

    CameraSettings value() { return value; }

    /** Shows {@code s} without reporting it back (a "set centre here" from the dialog). */
    void show(CameraSettings s) {
        value = s;
        showing = true;
        try {
            for (CameraSetting<?> setting : CameraSettings.SETTINGS) {
                Object v = s.get(setting);
                JComponent control = controls.get(setting.index());
                if (control instanceof JSpinner sp) sp.setValue(v);
                else if (control instanceof JCheckBox cb) cb.setSelected((Boolean) v);
                else ((JComboBox<?>) control).setSelectedItem(v);
            }
        } finally {
            showing = false;
        }
    }

    private JComponent control(CameraSetting<?> s) {
        Object v = value.get(s);
        switch (s.kind()) {
            case BOOLEAN -> {
                JCheckBox b = new JCheckBox("", (Boolean) v);
                b.addActionListener(e -> changed(s, b.isSelected()));
                return b;
            }
            case ENUM, WINDOW_SIZE -> {
                JComboBox<Object> box = new JComboBox<>(s.choices().toArray());
                box.setSelectedItem(v);
                box.addActionListener(e -> changed(s, box.getSelectedItem()));
                return box;
            }
            case INT -> {
                int max = Double.isInfinite(s.max()) ? LARGEST_INT : (int) s.max();
                JSpinner sp = new JSpinner(new SpinnerNumberModel((int) (Integer) v, (int) s.min(), max, (int) s.step()));
                sp.addChangeListener(e -> changed(s, ((Number) sp.getValue()).intValue()));
                return sp;
            }
            default -> {
                // an open lower bound (more than 0) starts one step above it
                double min = s.minOpen() ? s.min() + Math.min(s.step(), 0.01) : s.min();
                JSpinner sp = new JSpinner(new SpinnerNumberModel((double) (Double) v, min, s.max(), s.step()));
                sp.setEditor(new JSpinner.NumberEditor(sp, "0.###"));
                sp.addChangeListener(e -> changed(s, ((Number) sp.getValue()).doubleValue()));
                return sp;
            }
        }
    }

    private void changed(CameraSetting<?> s, Object v) {
        if (showing) return;
        try {
            CameraSettings next = value.with(s, v);
            onChange.accept(next);
            value = next;
        } catch (BadInputException e) {
            onRefused.accept(e.getMessage());
            show(value);
        }
    }
}
