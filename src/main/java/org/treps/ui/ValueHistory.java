package org.treps.ui;

import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import java.util.function.Consumer;
import javax.swing.undo.AbstractUndoableEdit;
import javax.swing.undo.UndoManager;

/**
 * An immutable value (a filter chain) with multi-level undo. Each edit stores the value before and
 * after, never the maps built from it, so a hundred edits cost a hundred small records. "Dirty"
 * means the value differs from the last saved one, so undoing back to it clears the marker.
 */
final class ValueHistory<T> {
    static final int LIMIT = 200;
    private final UndoManager undo = new UndoManager();
    private final List<Consumer<T>> listeners = new ArrayList<>();
    private T value;
    private T saved;

    ValueHistory(T initial) {
        this.value = initial;
        this.saved = initial;
        undo.setLimit(LIMIT);
    }

    T value() { return value; }

    /** Replaces the value as one undoable step named {@code what} ("add EdgeDetector"); no-op when equal. */
    void edit(String what, T next) {
        Objects.requireNonNull(next, "next");
        if (next.equals(value)) return;
        undo.addEdit(new Step(what, value, next));
        apply(next);
    }

    /** Replaces the value without an undo step (opening a file starts a new history). */
    void reset(T next) {
        undo.discardAllEdits();
        saved = next;
        apply(next);
    }

    void markSaved() {
        saved = value;
        fire();
    }

    boolean dirty() { return !Objects.equals(value, saved); }

    boolean canUndo() { return undo.canUndo(); }

    boolean canRedo() { return undo.canRedo(); }

    String undoName() { return undo.getUndoPresentationName(); }

    String redoName() { return undo.getRedoPresentationName(); }

    void undo() { if (undo.canUndo()) undo.undo(); }

    void redo() { if (undo.canRedo()) undo.redo(); }

    /** Called on every change of value or dirty state. */
    void onChange(Consumer<T> listener) { listeners.add(listener); }

    private void apply(T next) {
        value = next;
        fire();
    }

    private void fire() {
        for (Consumer<T> l : List.copyOf(listeners)) l.accept(value);
    }

    private final class Step extends AbstractUndoableEdit {
        private final String what;
        private final transient T before;
        private final transient T after;

        Step(String what, T before, T after) {
            this.what = what;
            this.before = before;
            this.after = after;
        }

        @Override public String getPresentationName() { return what; }

        @Override public void undo() {
            super.undo();
            apply(before);
        }

        @Override public void redo() {
            super.redo();
            apply(after);
        }
    }
}
