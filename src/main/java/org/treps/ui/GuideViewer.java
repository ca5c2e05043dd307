package org.treps.ui;

import java.awt.BorderLayout;
import java.awt.Desktop;
import java.awt.Dimension;
import java.awt.Window;
import java.net.URI;
import java.net.URL;
import java.util.logging.Level;
import javax.swing.JButton;
import javax.swing.JComponent;
import javax.swing.JDialog;
import javax.swing.JEditorPane;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JScrollPane;
import javax.swing.KeyStroke;
import javax.swing.event.HyperlinkEvent;
import javax.swing.text.html.HTMLDocument;
import javax.swing.text.html.HTMLEditorKit;
import org.treps.io.guide.GuidePages;

/**
 * Help > User guide: docs/user-guide.md from inside the jar, rendered as HTML with its screenshots. A link to
 * another doc opens it here, Back returns; a web link goes to the desktop's browser (or shows its address).
 */
final class GuideViewer extends JDialog {
    private final JEditorPane pane = new JEditorPane();
    private final JLabel status = new JLabel(" ");
    private final JButton back = new JButton("Back");
    private final java.util.ArrayDeque<URL> history = new java.util.ArrayDeque<>();
    private URL current;

    GuideViewer(Window owner) {
        super(owner, "TRePS user guide", ModalityType.MODELESS);
        setName("userGuide");
        pane.setName("userGuidePane");
        pane.setEditable(false);
        pane.setEditorKit(new HTMLEditorKit());
        pane.getAccessibleContext().setAccessibleName("User guide");
        pane.addHyperlinkListener(e -> {
            if (e.getEventType() == HyperlinkEvent.EventType.ACTIVATED) follow(e.getURL(), e.getDescription());
            else if (e.getEventType() == HyperlinkEvent.EventType.ENTERED) status.setText(e.getURL() == null ? e.getDescription() : e.getURL().toString());
            else status.setText(" ");
        });
        back.setName("userGuide.back");
        back.setMnemonic('B');
        back.setEnabled(false);
        back.addActionListener(e -> {
            if (!history.isEmpty()) show(history.pop(), false);
        });
        JButton close = new JButton("Close");
        close.setName("userGuide.close");
        close.setMnemonic('C');
        close.addActionListener(e -> dispose());
        JPanel buttons = new JPanel();
        buttons.add(back);
        buttons.add(close);
        JPanel south = new JPanel(new BorderLayout());
        status.setName("userGuide.status");
        south.add(status, BorderLayout.CENTER);
        south.add(buttons, BorderLayout.EAST);
        JScrollPane scroll = new JScrollPane(pane);
        scroll.setPreferredSize(new Dimension(840, 640));
        add(scroll, BorderLayout.CENTER);
        add(south, BorderLayout.SOUTH);
        getRootPane().registerKeyboardAction(e -> dispose(), KeyStroke.getKeyStroke("ESCAPE"), JComponent.WHEN_IN_FOCUSED_WINDOW);
        pack();
        setLocationRelativeTo(owner);
    }

    /** Opens the viewer on the user guide; an error (no docs in this build) ends in a one-line dialog. */
    static GuideViewer open(Window owner) {
        GuideViewer v = new GuideViewer(owner);
        try {
            v.show(GuidePages.url(GuidePages.GUIDE), false);
        } catch (RuntimeException e) {
            v.dispose();
            ErrorDialogs.show(owner, "opening the user guide", e);
            return null;
        }
        v.setVisible(true);
        return v;
    }

    URL page() { return current; }

    JEditorPane pane() { return pane; }

    /** What a click on a link does: a doc page opens here, anything else goes to the browser. */
    void follow(URL url, String description) {
        if (url == null) {
            status.setText("cannot follow " + description);
            return;
        }
        String path = url.getPath();
        boolean doc = ("jar".equals(url.getProtocol()) || "file".equals(url.getProtocol())) && path.endsWith(".md");
        if (doc) {
            show(url, true);
            return;
        }
        try {
            if (Desktop.isDesktopSupported() && Desktop.getDesktop().isSupported(Desktop.Action.BROWSE)) {
                Desktop.getDesktop().browse(URI.create(url.toString()));
                return;
            }
        } catch (java.io.IOException | RuntimeException e) {
            UiLog.get().log(Level.INFO, "no browser for " + url, e);
        }
        status.setText("Open in a browser: " + url);
    }

    private void show(URL page, boolean remember) {
        String html = GuidePages.html(page);
        if (remember && current != null) history.push(current);
        current = page;
        HTMLDocument doc = (HTMLDocument) pane.getEditorKit().createDefaultDocument();
        doc.setBase(page);
        // images load on the event thread as the page lays out: the page is whole when setText returns
        doc.setAsynchronousLoadPriority(-1);
        pane.setDocument(doc);
        pane.setText(html);
        pane.setCaretPosition(0);
        String name = page.getPath().substring(page.getPath().lastIndexOf('/') + 1);
        setTitle("TRePS user guide" + (name.equals(GuidePages.GUIDE) ? "" : " - " + name));
        back.setEnabled(!history.isEmpty());
    }
}
