package org.treps.kiosk;

import java.awt.AWTEvent;
import java.awt.EventQueue;
import java.awt.Toolkit;
import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import java.awt.event.MouseEvent;
import java.awt.event.WindowEvent;
import java.lang.reflect.Field;
import java.util.Locale;
import java.util.function.Consumer;
import org.treps.model.BadInputException;

/**
 * Locked kiosk mode: an event queue pushed in front of the system one that drops, for every window of the
 * process, all keys (Esc included), window-close requests (the window manager's close button, Alt+F4) and mouse
 * buttons and wheel, before any listener sees them. Only the exit chord gets through, as a call to
 * {@code onChord}. Filtering at the queue, rather than in the viewer's listeners, also covers the orbit behaviour's
 * own mouse listeners and whatever component has the focus. Mouse motion still passes: it only moves the light.
 */
public final class KioskLock extends EventQueue {
    /** A key with modifiers, as AWT reports them in {@link InputEvent#getModifiersEx()}. */
    public record Chord(int keyCode, int modifiers, String text) {
        public static final String DEFAULT = "ctrl+alt+Q";
        private static final int MODIFIER_MASK = InputEvent.CTRL_DOWN_MASK | InputEvent.ALT_DOWN_MASK
                | InputEvent.SHIFT_DOWN_MASK | InputEvent.META_DOWN_MASK | InputEvent.ALT_GRAPH_DOWN_MASK;

        /** "ctrl+alt+Q", "ctrl+shift+F12": modifiers (ctrl, alt, shift, meta, altgr) then one key, joined by '+'. */
        public static Chord parse(String text) {
            String[] parts = text.trim().split("\\s*\\+\\s*");
            int mods = 0;
            for (int i = 0; i < parts.length - 1; i++) {
                mods |= switch (parts[i].toLowerCase(Locale.ROOT)) {
                    case "ctrl", "control" -> InputEvent.CTRL_DOWN_MASK;
                    case "alt" -> InputEvent.ALT_DOWN_MASK;
                    case "shift" -> InputEvent.SHIFT_DOWN_MASK;
                    case "meta", "super" -> InputEvent.META_DOWN_MASK;
                    case "altgr" -> InputEvent.ALT_GRAPH_DOWN_MASK;
                    default -> throw new BadInputException("exit chord \"" + text + "\": unknown modifier \"" + parts[i]
                            + "\" (use ctrl, alt, shift, meta, altgr)");
                };
            }
            if (mods == 0 || (mods & ~InputEvent.SHIFT_DOWN_MASK) == 0)
                throw new BadInputException("exit chord \"" + text + "\": needs ctrl, alt, meta or altgr, or a visitor could type it");
            return new Chord(keyCode(parts[parts.length - 1], text), mods, text.trim());
        }

        private static int keyCode(String key, String text) {
            if (key.length() == 1) {
                int code = KeyEvent.getExtendedKeyCodeForChar(Character.toUpperCase(key.charAt(0)));
                if (code != KeyEvent.VK_UNDEFINED) return code;
            }
            try {
                Field f = KeyEvent.class.getField("VK_" + key.toUpperCase(Locale.ROOT));
                return f.getInt(null);
            } catch (ReflectiveOperationException e) {
                throw new BadInputException("exit chord \"" + text + "\": unknown key \"" + key + "\" (a letter, a digit, or a name such as F12, END)");
            }
        }

        boolean matches(KeyEvent e) {
            return e.getID() == KeyEvent.KEY_PRESSED && e.getKeyCode() == keyCode && (e.getModifiersEx() & MODIFIER_MASK) == modifiers;
        }
    }

    private final Chord chord;
    private final Runnable onChord;
    private final Consumer<String> ignored;

    /** @param ignored hears a short name of each input it drops ("Escape", "a window close request", "a mouse button") */
    private KioskLock(Chord chord, Runnable onChord, Consumer<String> ignored) {
        this.chord = chord;
        this.onChord = onChord;
        this.ignored = ignored;
    }

    /** Pushes the lock in front of the system event queue; {@link #unlock()} takes it away again. */
    static KioskLock install(Chord chord, Runnable onChord, Consumer<String> ignored) {
        KioskLock lock = new KioskLock(chord, onChord, ignored);
        Toolkit.getDefaultToolkit().getSystemEventQueue().push(lock);
        return lock;
    }

    @Override protected void dispatchEvent(AWTEvent event) {
        if (event instanceof KeyEvent k) {
            if (chord.matches(k)) onChord.run();
            else if (k.getID() == KeyEvent.KEY_PRESSED && !isModifier(k.getKeyCode())) ignored.accept(KeyEvent.getKeyText(k.getKeyCode()));
            return;
        }
        if (event.getID() == WindowEvent.WINDOW_CLOSING) {
            ignored.accept("a window close request");
            return;
        }
        if (event instanceof MouseEvent m && m.getID() != MouseEvent.MOUSE_MOVED && m.getID() != MouseEvent.MOUSE_ENTERED
                && m.getID() != MouseEvent.MOUSE_EXITED) {
            if (m.getID() == MouseEvent.MOUSE_PRESSED) ignored.accept("a mouse button");
            return;
        }
        super.dispatchEvent(event);
    }

    private static boolean isModifier(int code) {
        return code == KeyEvent.VK_CONTROL || code == KeyEvent.VK_ALT || code == KeyEvent.VK_SHIFT || code == KeyEvent.VK_META
                || code == KeyEvent.VK_ALT_GRAPH;
    }

    /** Hands event dispatch back to the queue below (tests in one JVM; a kiosk process just exits). */
    void unlock() {
        pop();
    }
}
