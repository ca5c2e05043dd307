package org.treps.ui;

import java.awt.datatransfer.DataFlavor;
import java.awt.datatransfer.StringSelection;
import java.awt.datatransfer.Transferable;
import java.awt.datatransfer.UnsupportedFlavorException;
import java.io.IOException;
import javax.swing.JComponent;
import javax.swing.JTree;
import javax.swing.TransferHandler;
import javax.swing.tree.DefaultMutableTreeNode;
import javax.swing.tree.TreePath;

/**
 * Reorders filters by drag and drop within one tree. Dropping between rows inserts there; dropping
 * onto a filter (or one of its parameters) moves the dragged filter to that filter's place.
 */
final class FilterDragHandler extends TransferHandler {
    private static final String PREFIX = "treps-filter:";
    private final FilterTreePane pane;

    FilterDragHandler(FilterTreePane pane) {
        this.pane = pane;
    }

    @Override public int getSourceActions(JComponent c) { return MOVE; }

    @Override protected Transferable createTransferable(JComponent c) {
        int i = pane.selectedIndex();
        return i < 0 ? null : new StringSelection(PREFIX + pane.side() + ":" + i);
    }

    @Override public boolean canImport(TransferSupport support) {
        return support.isDrop() && support.isDataFlavorSupported(DataFlavor.stringFlavor) && target(support) >= 0;
    }

    @Override public boolean importData(TransferSupport support) {
        if (!canImport(support)) return false;
        int from = source(support);
        int to = target(support);
        if (from < 0 || to < 0) return false;
        JTree.DropLocation drop = (JTree.DropLocation) support.getDropLocation();
        // an insertion point counts gaps, so moving down past itself lands one earlier
        if (drop.getChildIndex() >= 0 && to > from) to--;
        pane.moveTo(from, Math.min(to, pane.entries().size() - 1));
        return true;
    }

    private int source(TransferSupport support) {
        try {
            String s = (String) support.getTransferable().getTransferData(DataFlavor.stringFlavor);
            String mine = PREFIX + pane.side() + ":";
            return s.startsWith(mine) ? Integer.parseInt(s.substring(mine.length())) : -1;
        } catch (UnsupportedFlavorException | IOException | NumberFormatException e) {
            return -1;
        }
    }

    private int target(TransferSupport support) {
        JTree.DropLocation drop = (JTree.DropLocation) support.getDropLocation();
        TreePath path = drop.getPath();
        if (path == null) return -1;
        DefaultMutableTreeNode node = (DefaultMutableTreeNode) path.getLastPathComponent();
        if (drop.getChildIndex() >= 0) return node.isRoot() ? drop.getChildIndex() : -1;
        Object u = node.getUserObject();
        if (u instanceof FilterNodes.FilterRow f) return f.index();
        if (u instanceof FilterNodes.ParamRow p) return p.filterIndex();
        return -1;
    }
}
