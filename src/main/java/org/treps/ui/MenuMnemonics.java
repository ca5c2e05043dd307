package org.treps.ui;

import java.awt.Component;
import java.util.HashSet;
import java.util.Set;
import javax.swing.JMenu;
import javax.swing.JMenuBar;
import javax.swing.JMenuItem;

/**
 * Gives every menu item that has none a mnemonic no sibling uses: the first letter of a word of its label that is
 * free, else any free letter of it, else a free digit. Items whose mnemonic was chosen by hand keep it.
 */
final class MenuMnemonics {
    private MenuMnemonics() {}

    static void assign(JMenuBar bar) {
        for (Component c : bar.getComponents()) if (c instanceof JMenu m) assign(m);
    }

    static void assign(JMenu menu) {
        Set<Integer> used = new HashSet<>();
        Component[] items = menu.getMenuComponents();
        for (Component c : items) if (c instanceof JMenuItem i && i.getMnemonic() != 0) used.add(i.getMnemonic());
        for (Component c : items) {
            if (!(c instanceof JMenuItem item)) continue;
            if (item.getMnemonic() == 0) {
                int key = choose(item.getText(), used);
                if (key != 0) {
                    item.setMnemonic(key);
                    used.add(key);
                }
            }
            if (item instanceof JMenu sub) assign(sub);
        }
    }

    /** The key code (upper-case letter or digit) for {@code label}, or 0 when none is free. */
    static int choose(String label, Set<Integer> used) {
        String text = label == null ? "" : label;
        for (int i = 0; i < text.length(); i++) {
            char ch = text.charAt(i);
            boolean wordStart = i == 0 || !Character.isLetterOrDigit(text.charAt(i - 1));
            if (wordStart && isKey(ch) && !used.contains(key(ch))) return key(ch);
        }
        for (int i = 0; i < text.length(); i++) if (isKey(text.charAt(i)) && !used.contains(key(text.charAt(i)))) return key(text.charAt(i));
        for (char d = '1'; d <= '9'; d++) if (!used.contains((int) d)) return d;
        return 0;
    }

    private static boolean isKey(char ch) {
        return ch < 128 && Character.isLetterOrDigit(ch);
    }

    private static int key(char ch) {
        return Character.toUpperCase(ch);
    }
}
