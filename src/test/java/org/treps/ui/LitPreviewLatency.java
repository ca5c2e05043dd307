package org.treps.ui;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.Callable;
import javax.swing.SwingUtilities;
import org.treps.render.Varnish;

/**
 * The designer's Lit preview as a user meets it, in a fresh JVM: the real main window opens
 * samples/astronaut-strokes, builds it with the Lit preview hidden, then shows Lit (round 0: new maps, the first
 * preview of the session) and moves the varnish gloss between 0.4 and 0 (rounds 1..N). Each round prints the time
 * from the change on the event thread to the reduced and to the full picture reaching the pane, polled every 2 ms
 * (docs/performance.md, "The designer's Lit preview"). {@code cold} leaves out the renderer's warm-up
 * (PreviewRenderer.warmUp) that the first tab starts. Needs a display:
 * <pre>xvfb-run -a java -cp target/test-classes:target/classes:DEPS org.treps.ui.LitPreviewLatency [rounds [cold]]</pre>
 */
public final class LitPreviewLatency {
    public static void main(String[] args) throws Exception {
        int rounds = args.length > 0 ? Integer.parseInt(args[0]) : 6;
        if (args.length > 1 && args[1].equals("cold")) LitPreview.WARMING.set(true);   // as if it had run: it never starts
        System.setProperty(UiSettings.DIR_PROPERTY, Files.createTempDirectory("treps-latency").toString());
        MainWindow main = edt(() -> TrepsGui.open(null));
        edt(() -> { main.openPainting(Path.of("samples", "astronaut-strokes").toAbsolutePath()); return null; });
        while (edt(() -> main.currentTab() == null || main.currentTab().painting() == null)) Thread.sleep(20);
        PaintingTab tab = edt(main::currentTab);
        edt(() -> { tab.build(s -> {}); return null; });
        while (edt(() -> tab.building() || tab.surface() == null)) Thread.sleep(20);
        for (int round = 0; round <= rounds; round++) {
            LitPreview preview = tab.litPreview();
            int firstBefore = edt(preview::firstPictures), fullBefore = edt(preview::renders);
            double gloss = round % 2 == 1 ? 0.4 : 0;
            long start = System.nanoTime();
            if (round == 0) edt(() -> { tab.showMode(PreviewMode.LIT); return null; });
            else edt(() -> { tab.litControls().setVarnish(Varnish.NONE.withGloss(gloss)); return null; });
            long first = 0, full = 0;
            while (full == 0) {
                if (first == 0 && edt(preview::firstPictures) > firstBefore) first = System.nanoTime();
                if (edt(preview::renders) > fullBefore) full = System.nanoTime();
                Thread.sleep(2);
            }
            System.out.printf("%-22s first picture %5.0f ms, full %5.0f ms; load %s%n",
                    round == 0 ? "round 0 (Lit shown)" : "round " + round + " (gloss " + gloss + ")",
                    (first - start) / 1e6, (full - start) / 1e6, Files.readString(Path.of("/proc/loadavg")).trim());
        }
        System.exit(0);
    }

    private static <T> T edt(Callable<T> c) throws Exception {
        Object[] result = new Object[1];
        Exception[] failure = new Exception[1];
        SwingUtilities.invokeAndWait(() -> {
            try {
                result[0] = c.call();
            } catch (Exception e) {
                failure[0] = e;
            }
        });
        if (failure[0] != null) throw failure[0];
        @SuppressWarnings("unchecked") T t = (T) result[0];
        return t;
    }
}
