package org.treps.ui;

import java.awt.GridBagConstraints;
import java.awt.GridBagLayout;
import java.awt.Insets;
import java.lang.reflect.Constructor;
import java.lang.reflect.RecordComponent;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.function.Consumer;
import javax.swing.JCheckBox;
import javax.swing.JComboBox;
import javax.swing.JComponent;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JSpinner;
import javax.swing.SpinnerNumberModel;
import org.treps.model.BadInputException;
import org.treps.model.CameraSettings;

/**
 * One control per {@link CameraSettings} field, in the record's order, each bounded by the range the
 * record's constructor enforces. Every change makes a new settings value and hands it on at once.
 */
final class CameraSettingsForm extends JPanel {
    /** Ranges and steps of the numeric fields, as CameraSettings validates them. */
    private static final Map<String, double[]> RANGES = new LinkedHashMap<>();
    static {
        RANGES.put("cameraIndex", new double[] {0, 15, 1});
        RANGES.put("trackingSize", new double[] {20, 480, 5});
        RANGES.put("threshold", new double[] {0, 255, 5});
        RANGES.put("scaleFactor", new double[] {0.05, 1, 0.05});
        RANGES.put("eyeX", new double[] {0, 1, 0.05});
        RANGES.put("eyeY", new double[] {0, 1, 0.05});
        RANGES.put("rotationX", new double[] {0, 90, 1});
        RANGES.put("rotationY", new double[] {0, 90, 1});
        RANGES.put("minCutoffHz", new double[] {0.01, 100, 0.1});
        RANGES.put("beta", new double[] {0, 10, 0.01});
        RANGES.put("holdSeconds", new double[] {0, 60, 0.5});
        RANGES.put("easeSeconds", new double[] {0, 60, 0.5});
        RANGES.put("centreX", new double[] {0, 1, 0.01});
        RANGES.put("centreY", new double[] {0, 1, 0.01});
    }

    private final RecordComponent[] fields = CameraSettings.class.getRecordComponents();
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
        for (int i = 0; i < fields.length; i++) {
            RecordComponent f = fields[i];
            c.gridy = i;
            c.gridx = 0;
            c.fill = GridBagConstraints.NONE;
            add(new JLabel(words(f.getName())), c);
            JComponent control = control(i, f);
            control.setName("camera." + f.getName());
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
            for (int i = 0; i < fields.length; i++) {
                Object v = get(s, i);
                JComponent control = controls.get(i);
                if (control instanceof JSpinner sp) sp.setValue(v);
                else if (control instanceof JCheckBox cb) cb.setSelected((Boolean) v);
                else ((JComboBox<?>) control).setSelectedItem(v);
            }
        } finally {
            showing = false;
        }
    }

    private JComponent control(int index, RecordComponent f) {
        Class<?> type = f.getType();
        Object v = get(value, index);
        if (type == boolean.class) {
            JCheckBox b = new JCheckBox("", (Boolean) v);
            b.addActionListener(e -> changed(index, b.isSelected()));
            return b;
        }
        if (type.isEnum()) {
            JComboBox<Object> box = new JComboBox<>(type.getEnumConstants());
            box.setSelectedItem(v);
            box.addActionListener(e -> changed(index, box.getSelectedItem()));
            return box;
        }
        double[] r = RANGES.get(f.getName());
        if (r == null) throw new IllegalStateException("no range for camera setting " + f.getName());
        SpinnerNumberModel model = type == int.class
                ? new SpinnerNumberModel((int) (Integer) v, (int) r[0], (int) r[1], (int) r[2])
                : new SpinnerNumberModel((double) (Double) v, r[0], r[1], r[2]);
        JSpinner s = new JSpinner(model);
        if (type == double.class) s.setEditor(new JSpinner.NumberEditor(s, "0.###"));
        s.addChangeListener(e -> changed(index, type == int.class ? (Object) ((Number) s.getValue()).intValue() : (Object) ((Number) s.getValue()).doubleValue()));
        return s;
    }

    private void changed(int index, Object v) {
        if (showing) return;
        try {
            value = with(value, index, v);
            onChange.accept(value);
        } catch (BadInputException e) {
            onRefused.accept(e.getMessage());
            show(value);
        }
    }

    private Object get(CameraSettings s, int index) {
        try {
            return fields[index].getAccessor().invoke(s);
        } catch (ReflectiveOperationException e) {
            throw new IllegalStateException(e);
        }
    }

    /** A copy of {@code s} with field {@code index} replaced, through the record's validating constructor. */
    private CameraSettings with(CameraSettings s, int index, Object v) {
        Object[] args = new Object[fields.length];
        Class<?>[] types = new Class<?>[fields.length];
        for (int i = 0; i < fields.length; i++) {
            args[i] = i == index ? v : get(s, i);
            types[i] = fields[i].getType();
        }
        try {
            Constructor<CameraSettings> k = CameraSettings.class.getDeclaredConstructor(types);
            return k.newInstance(args);
        } catch (java.lang.reflect.InvocationTargetException e) {
            if (e.getCause() instanceof BadInputException b) throw b;
            throw new IllegalStateException(e.getCause());
        } catch (ReflectiveOperationException e) {
            throw new IllegalStateException(e);
        }
    }

    /** "minCutoffHz" as "Min cutoff hz". */
    static String words(String camel) {
        String spaced = camel.replaceAll("([a-z])([A-Z])", "$1 $2").toLowerCase();
        return Character.toUpperCase(spaced.charAt(0)) + spaced.substring(1);
    }
}
