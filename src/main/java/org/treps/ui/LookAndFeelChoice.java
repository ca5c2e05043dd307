package org.treps.ui;

import com.formdev.flatlaf.FlatDarkLaf;
import com.formdev.flatlaf.FlatLightLaf;
import java.awt.Window;
import javax.swing.LookAndFeel;
import javax.swing.SwingUtilities;
import javax.swing.UIManager;
import javax.swing.UnsupportedLookAndFeelException;

/** The looks a designer may pick; the choice is remembered in the settings. */
enum LookAndFeelChoice {
    SYSTEM("System"),
    NIMBUS("Nimbus"),
    FLAT_LIGHT("FlatLaf Light"),
    FLAT_DARK("FlatLaf Dark");

    final String label;

    LookAndFeelChoice(String label) {
        this.label = label;
    }

    static LookAndFeelChoice parse(String name, LookAndFeelChoice fallback) {
        for (LookAndFeelChoice c : values()) if (c.name().equals(name)) return c;
        return fallback;
    }

    /** Installs this look and repaints every open window in it. */
    void apply() throws UnsupportedLookAndFeelException, ReflectiveOperationException {
        switch (this) {
            case SYSTEM -> UIManager.setLookAndFeel(UIManager.getSystemLookAndFeelClassName());
            case NIMBUS -> UIManager.setLookAndFeel(nimbusClass());
            case FLAT_LIGHT -> UIManager.setLookAndFeel((LookAndFeel) new FlatLightLaf());
            case FLAT_DARK -> UIManager.setLookAndFeel((LookAndFeel) new FlatDarkLaf());
        }
        for (Window w : Window.getWindows()) {
            SwingUtilities.updateComponentTreeUI(w);
            w.validate();
        }
    }

    /** Whether the installed look is this one. */
    boolean isCurrent() {
        LookAndFeel laf = UIManager.getLookAndFeel();
        if (laf == null) return false;
        return switch (this) {
            case SYSTEM -> laf.getClass().getName().equals(UIManager.getSystemLookAndFeelClassName());
            case NIMBUS -> laf.getClass().getName().equals(nimbusClass());
            case FLAT_LIGHT -> laf instanceof FlatLightLaf;
            case FLAT_DARK -> laf instanceof FlatDarkLaf;
        };
    }

    private static String nimbusClass() {
        for (UIManager.LookAndFeelInfo info : UIManager.getInstalledLookAndFeels())
            if (info.getName().equals("Nimbus")) return info.getClassName();
        return "javax.swing.plaf.nimbus.NimbusLookAndFeel";
    }
}
