package org.treps.ui;

import java.awt.Component;
import javax.swing.JLabel;

/** A label that names its field for screen readers and focus (setLabelFor): every form label is made here. */
final class FormLabel {
    private FormLabel() {}

    static JLabel of(String text, Component field) {
        JLabel label = new JLabel(text);
        label.setLabelFor(field);
        // a check box with no words of its own would be read out as "check box": it takes the label's
        if (field instanceof javax.swing.AbstractButton b && (b.getText() == null || b.getText().isBlank()))
            b.getAccessibleContext().setAccessibleName(text.trim());
        return label;
    }
}
