package org.treps.ui;

import java.awt.event.ActionEvent;
import javax.swing.AbstractAction;
import javax.swing.KeyStroke;

/**
 * One user command, shared by the menu, the toolbar and the context menus so that its name,
 * tooltip, shortcut and enabled state are defined once.
 */
final class UiAction extends AbstractAction {
    private final transient Runnable handler;

    /**
     * @param id          a stable name, used as the action command and by tests to find the button
     * @param accelerator a {@link KeyStroke#getKeyStroke(String)} text such as "ctrl O", or null
     */
    UiAction(String id, String label, String tooltip, String accelerator, Runnable handler) {
        super(label);
        this.handler = handler;
        putValue(ACTION_COMMAND_KEY, id);
        putValue(SHORT_DESCRIPTION, accelerator == null ? tooltip : tooltip + " (" + shortcutText(accelerator) + ")");
        putValue("treps.tooltip", tooltip);
        if (accelerator != null) {
            KeyStroke key = KeyStroke.getKeyStroke(accelerator);
            if (key == null) throw new IllegalArgumentException("not a key stroke: " + accelerator);
            putValue(ACCELERATOR_KEY, key);
        }
    }

    String id() { return (String) getValue(ACTION_COMMAND_KEY); }

    String label() { return (String) getValue(NAME); }

    /** The tooltip without the shortcut suffix. */
    String tooltip() { return (String) getValue("treps.tooltip"); }

    KeyStroke accelerator() { return (KeyStroke) getValue(ACCELERATOR_KEY); }

    @Override public void actionPerformed(ActionEvent e) {
        handler.run();
    }

    /** "ctrl shift S" as a person reads it: "Ctrl+Shift+S". */
    static String shortcutText(String accelerator) {
        KeyStroke key = KeyStroke.getKeyStroke(accelerator);
        String mods = java.awt.event.InputEvent.getModifiersExText(key.getModifiers());
        String k = java.awt.event.KeyEvent.getKeyText(key.getKeyCode());
        return mods.isEmpty() ? k : mods + "+" + k;
    }

    static String shortcutText(KeyStroke key) {
        String mods = java.awt.event.InputEvent.getModifiersExText(key.getModifiers());
        String k = java.awt.event.KeyEvent.getKeyText(key.getKeyCode());
        return mods.isEmpty() ? k : mods + "+" + k;
    }
}
