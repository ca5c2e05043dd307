package org.treps.ui;

import java.awt.BorderLayout;
import java.awt.event.KeyEvent;
import java.awt.event.MouseAdapter;
import java.awt.event.MouseEvent;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.function.BiConsumer;
import java.util.function.Consumer;
import javax.swing.DropMode;
import javax.swing.JButton;
import javax.swing.JComponent;
import javax.swing.JMenu;
import javax.swing.JMenuItem;
import javax.swing.JPanel;
import javax.swing.JPopupMenu;
import javax.swing.JScrollPane;
import javax.swing.JToolBar;
import javax.swing.JTree;
import javax.swing.KeyStroke;
import javax.swing.tree.DefaultMutableTreeNode;
import javax.swing.tree.DefaultTreeModel;
import javax.swing.tree.TreePath;
import javax.swing.tree.TreeSelectionModel;
import org.treps.filters.Filter;
import org.treps.filters.FilterType;
import org.treps.filters.Filters;
import org.treps.filters.Param;

/**
 * One of the two filter trees: a row per filter, its parameters as child rows edited in place.
 * Every change is handed to {@code onEdit} as a whole new list (named for the undo menu); the pane
 * itself only shows what {@link #show} gives it, so undo, load and presets all redraw the same way.
 */
final class FilterTreePane extends JPanel {
    private final ChainDraft.Side side;
    private final DefaultMutableTreeNode root = new DefaultMutableTreeNode("filters");
    private final DefaultTreeModel model;
    private final JTree tree;
    private final BiConsumer<String, List<ChainDraft.Entry>> onEdit;
    private final Consumer<String> onRefused;
    private final Map<String, UiAction> actions = new LinkedHashMap<>();
    private final JMenu addMenu = new JMenu("Add filter");
    private List<ChainDraft.Entry> entries = List.of();

    /**
     * @param onEdit    receives the undo name and the new list of filters
     * @param onRefused receives the reason when an edit would make an invalid filter or chain
     */
    FilterTreePane(ChainDraft.Side side, BiConsumer<String, List<ChainDraft.Entry>> onEdit, Consumer<String> onRefused) {
        super(new BorderLayout());
        this.side = side;
        this.onEdit = onEdit;
        this.onRefused = onRefused;
        String kind = side == ChainDraft.Side.STROKE ? "stroke" : "texture";
        setName(kind + "Pane");
        model = new DefaultTreeModel(root) {
            @Override public void valueForPathChanged(TreePath path, Object newValue) { commitParam(path, newValue); }
        };
        tree = new JTree(model) {
            @Override public boolean isPathEditable(TreePath path) {
                return isEditable() && node(path).getUserObject() instanceof FilterNodes.ParamRow;
            }
        };
        tree.setName(kind + "Tree");
        tree.setRootVisible(false);
        tree.setShowsRootHandles(true);
        tree.setEditable(true);
        tree.setCellEditor(new ParamEditor());
        tree.setInvokesStopCellEditing(true);
        tree.getSelectionModel().setSelectionMode(TreeSelectionModel.SINGLE_TREE_SELECTION);
        tree.setToolTipText("");
        tree.setDragEnabled(true);
        tree.setDropMode(DropMode.ON_OR_INSERT);
        tree.setTransferHandler(new FilterDragHandler(this));
        tree.addTreeSelectionListener(e -> refreshActions());
        defineActions(kind);
        tree.addMouseListener(new MouseAdapter() {
            @Override public void mousePressed(MouseEvent e) { popup(e); }
            @Override public void mouseReleased(MouseEvent e) { popup(e); }
        });
        tree.getInputMap().put(KeyStroke.getKeyStroke(KeyEvent.VK_DELETE, 0), "remove");
        tree.getActionMap().put("remove", actions.get("remove"));
        add(toolBar(kind), BorderLayout.NORTH);
        add(new JScrollPane(tree), BorderLayout.CENTER);
        refreshActions();
    }

    private void defineActions(String kind) {
        for (FilterType<?> t : Filters.all()) {
            if (side == ChainDraft.Side.STROKE ? !t.stroke() : !t.texture()) continue;
            JMenuItem item = new JMenuItem(t.name());
            item.setName("add." + t.name());
            item.setToolTipText(t.summary());
            item.addActionListener(e -> addFilter(t));
            addMenu.add(item);
        }
        addMenu.setName("addMenu");
        actions.put("remove", new UiAction("remove", "Remove", "Remove the selected " + kind + " filter", "DELETE", this::remove));
        actions.put("duplicate", new UiAction("duplicate", "Duplicate", "Add a copy of the selected filter below it", null, this::duplicate));
        actions.put("toggle", new UiAction("toggle", "On/Off", "Switch the selected filter off (kept, but skipped by Build) or on again", null, this::toggle));
        actions.put("up", new UiAction("up", "Up", "Move the selected filter earlier (drag and drop works too)", null, () -> move(-1)));
        actions.put("down", new UiAction("down", "Down", "Move the selected filter later (drag and drop works too)", null, () -> move(+1)));
    }

    private JToolBar toolBar(String kind) {
        JToolBar bar = new JToolBar();
        bar.setFloatable(false);
        JButton add = new JButton("Add \u25be");
        add.setName(kind + ".add");
        add.setToolTipText("Add a " + kind + " filter at the end, or after the selected one");
        add.addActionListener(e -> {
            JPopupMenu p = new JPopupMenu();
            for (java.awt.Component c : addMenu.getMenuComponents()) p.add(copy((JMenuItem) c));
            p.show(add, 0, add.getHeight());
        });
        bar.add(add);
        for (Map.Entry<String, UiAction> a : actions.entrySet()) {
            JButton b = bar.add(a.getValue());
            b.setName(kind + "." + a.getKey());
            b.setFocusable(false);
        }
        return bar;
    }

    private JMenuItem copy(JMenuItem original) {
        JMenuItem item = new JMenuItem(original.getText());
        item.setName(original.getName());
        item.setToolTipText(original.getToolTipText());
        for (var l : original.getActionListeners()) item.addActionListener(l);
        return item;
    }

    private void popup(MouseEvent e) {
        if (!e.isPopupTrigger()) return;
        TreePath path = tree.getPathForLocation(e.getX(), e.getY());
        if (path != null) tree.setSelectionPath(path);
        JPopupMenu menu = new JPopupMenu();
        menu.setName("filterPopup");
        JMenu add = new JMenu("Add filter");
        for (java.awt.Component c : addMenu.getMenuComponents()) add.add(copy((JMenuItem) c));
        menu.add(add);
        menu.addSeparator();
        for (UiAction a : actions.values()) menu.add(a);
        menu.show(tree, e.getX(), e.getY());
    }

    JTree tree() { return tree; }

    List<ChainDraft.Entry> entries() { return entries; }

    ChainDraft.Side side() { return side; }

    /** Redraws from {@code list}, keeping which filters were expanded and what was selected. */
    void show(List<ChainDraft.Entry> list) {
        if (tree.isEditing()) tree.cancelEditing();
        int selected = selectedIndex();
        // remember what the designer folded away; everything else, new filters included, shows its parameters
        List<Integer> collapsed = new ArrayList<>();
        for (int i = 0; i < root.getChildCount(); i++)
            if (tree.isCollapsed(new TreePath(((DefaultMutableTreeNode) root.getChildAt(i)).getPath()))) collapsed.add(i);
        boolean sameLength = list.size() == entries.size();
        entries = List.copyOf(list);
        root.removeAllChildren();
        for (int i = 0; i < entries.size(); i++) {
            ChainDraft.Entry e = entries.get(i);
            DefaultMutableTreeNode f = new DefaultMutableTreeNode(new FilterNodes.FilterRow(i, e));
            Map<String, Object> values = e.filter().type().valuesOf(e.filter());
            for (Param p : e.filter().type().params()) f.add(new DefaultMutableTreeNode(new FilterNodes.ParamRow(i, p, values.get(p.name())), false));
            root.add(f);
        }
        model.reload();
        for (int i = 0; i < root.getChildCount(); i++)
            if (!(sameLength && collapsed.contains(i))) tree.expandPath(new TreePath(((DefaultMutableTreeNode) root.getChildAt(i)).getPath()));
        if (selected >= 0 && selected < entries.size()) select(selected);
        refreshActions();
    }

    void select(int index) {
        TreePath p = new TreePath(((DefaultMutableTreeNode) root.getChildAt(index)).getPath());
        tree.setSelectionPath(p);
        tree.scrollPathToVisible(p);
    }

    /** The filter the selection is on (a filter row or one of its parameters), or -1. */
    int selectedIndex() {
        TreePath p = tree.getSelectionPath();
        if (p == null) return -1;
        Object u = node(p).getUserObject();
        if (u instanceof FilterNodes.FilterRow f) return f.index();
        if (u instanceof FilterNodes.ParamRow r) return r.filterIndex();
        return -1;
    }

    private static DefaultMutableTreeNode node(TreePath p) { return (DefaultMutableTreeNode) p.getLastPathComponent(); }

    private void refreshActions() {
        int i = selectedIndex();
        actions.get("remove").setEnabled(i >= 0);
        actions.get("duplicate").setEnabled(i >= 0);
        actions.get("toggle").setEnabled(i >= 0);
        actions.get("up").setEnabled(i > 0);
        actions.get("down").setEnabled(i >= 0 && i < entries.size() - 1);
    }

    void addFilter(FilterType<?> type) {
        int at = selectedIndex() < 0 ? entries.size() : selectedIndex() + 1;
        List<ChainDraft.Entry> next = new ArrayList<>(entries);
        next.add(at, new ChainDraft.Entry(type.defaults(), true));
        edit("add " + type.name(), next, at);
    }

    private void remove() {
        int i = selectedIndex();
        if (i < 0) return;
        List<ChainDraft.Entry> next = new ArrayList<>(entries);
        ChainDraft.Entry gone = next.remove(i);
        edit("remove " + gone.filter().name(), next, Math.min(i, next.size() - 1));
    }

    private void duplicate() {
        int i = selectedIndex();
        if (i < 0) return;
        List<ChainDraft.Entry> next = new ArrayList<>(entries);
        next.add(i + 1, entries.get(i));
        edit("duplicate " + entries.get(i).filter().name(), next, i + 1);
    }

    private void toggle() {
        int i = selectedIndex();
        if (i < 0) return;
        List<ChainDraft.Entry> next = new ArrayList<>(entries);
        next.set(i, entries.get(i).toggled());
        edit((next.get(i).enabled() ? "switch on " : "switch off ") + entries.get(i).filter().name(), next, i);
    }

    private void move(int delta) {
        int i = selectedIndex();
        if (i < 0) return;
        moveTo(i, i + delta);
    }

    /** Moves the filter at {@code from} so it ends up at position {@code to}; the drag handler uses this too. */
    void moveTo(int from, int to) {
        if (from < 0 || from >= entries.size() || to < 0 || to >= entries.size() || from == to) return;
        List<ChainDraft.Entry> next = new ArrayList<>(entries);
        ChainDraft.Entry e = next.remove(from);
        next.add(to, e);
        edit("move " + e.filter().name(), next, to);
    }

    private void commitParam(TreePath path, Object newValue) {
        if (!(node(path).getUserObject() instanceof FilterNodes.ParamRow row)) return;
        ChainDraft.Entry e = entries.get(row.filterIndex());
        Map<String, Object> values = new LinkedHashMap<>(e.filter().type().valuesOf(e.filter()));
        if (java.util.Objects.equals(values.get(row.param().name()), newValue)) return;
        values.put(row.param().name(), newValue);
        Filter changed;
        try {
            changed = e.filter().type().create(values);
        } catch (IllegalArgumentException ex) {
            // cross-parameter rules (sigmaSmall < sigmaLarge) are the filter's own; say which one refused
            onRefused.accept(e.filter().name() + ": " + ex.getMessage());
            show(entries);
            return;
        }
        List<ChainDraft.Entry> next = new ArrayList<>(entries);
        next.set(row.filterIndex(), new ChainDraft.Entry(changed, e.enabled()));
        edit("change " + e.filter().name() + " " + row.param().name(), next, row.filterIndex());
    }

    private void edit(String what, List<ChainDraft.Entry> next, int select) {
        onEdit.accept(what, next);
        if (select >= 0 && select < entries.size() && entries.equals(next)) select(select);
    }

    JComponent addMenuForTests() { return addMenu; }

    UiAction action(String id) { return actions.get(id); }
}
