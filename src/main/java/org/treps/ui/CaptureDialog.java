package org.treps.ui;

import java.awt.BorderLayout;
import java.awt.GridBagConstraints;
import java.awt.GridBagLayout;
import java.awt.Image;
import java.awt.Insets;
import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.util.Locale;
import java.util.concurrent.CancellationException;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.function.Consumer;
import javax.swing.BorderFactory;
import javax.swing.ImageIcon;
import javax.swing.JButton;
import javax.swing.JComboBox;
import javax.swing.JDialog;
import javax.swing.JFileChooser;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JProgressBar;
import javax.swing.JTextField;
import javax.swing.SwingUtilities;
import javax.swing.SwingWorker;
import org.treps.io.capture.CaptureJob;
import org.treps.io.maps.NormalMapFiles;
import org.treps.model.BadInputException;
import org.treps.model.YAxis;

/**
 * File > Capture from photos...: an LP file or a folder of photos (sphere mode), the lights on a hemisphere plot,
 * the fit with a progress bar and Cancel, the normal map's preview, and the capture folder opened as a tab.
 * The work is {@link CaptureJob}'s, the same as `treps capture --out-dir`.
 */
final class CaptureDialog extends JDialog {
    private static final long serialVersionUID = 1L;
    static final String FROM_LP = "From the LP file", SPHERE_AUTO = "From the sphere, found", SPHERE_AT = "From the sphere at X,Y,R";

    private final JTextField input = field("capture.input", 28), outDir = field("capture.outDir", 28);
    private final JTextField sphereAt = field("capture.sphereAt", 10), pixelMm = field("capture.pixelMm", 6);
    private final JComboBox<String> lights = new JComboBox<>(new String[] {FROM_LP, SPHERE_AUTO, SPHERE_AT});
    private final HemispherePlot plot = new HemispherePlot();
    private final JLabel preview = new JLabel("", JLabel.CENTER), status = new JLabel(" ");
    private final JProgressBar progress = new JProgressBar(0, 1000);
    private final JButton run = new JButton("Capture"), cancel = new JButton("Cancel");
    private final transient Consumer<Path> open;
    private transient AtomicBoolean cancelled;
    private transient SwingWorker<CaptureJob.Result, Void> worker;

    /** @param open opens a finished capture folder as a tab */
    CaptureDialog(java.awt.Window owner, Consumer<Path> open) {
        super(owner, "Capture from photos", ModalityType.MODELESS);
        this.open = open;
        setName("captureDialog");
        lights.setName("capture.lightsFrom");
        preview.setName("capture.preview");
        preview.setPreferredSize(new java.awt.Dimension(220, 220));
        preview.setBorder(BorderFactory.createTitledBorder("Normal map"));
        plot.setBorder(BorderFactory.createTitledBorder("Lights"));
        status.setName("capture.status");
        progress.setName("capture.progress");
        run.setName("capture.run");
        cancel.setName("capture.cancel");
        cancel.setEnabled(false);

        JPanel form = new JPanel(new GridBagLayout());
        GridBagConstraints c = new GridBagConstraints();
        c.insets = new Insets(3, 4, 3, 4);
        c.anchor = GridBagConstraints.WEST;
        row(form, c, 0, "Photos (LP file or folder):", input, browse("capture.browseInput", true, input));
        row(form, c, 1, "Lights:", lights, sphereAt);
        row(form, c, 2, "Pixel size on the canvas (mm):", pixelMm, new JLabel("optional: gives the depth in mm"));
        row(form, c, 3, "Output folder:", outDir, browse("capture.browseOut", false, outDir));
        sphereAt.setEnabled(false);
        sphereAt.setToolTipText("The sphere's centre and radius in pixels, from the photo's top-left corner");
        lights.addActionListener(e -> { sphereAt.setEnabled(SPHERE_AT.equals(lights.getSelectedItem())); showLights(); });
        input.addActionListener(e -> showLights());

        JPanel pictures = new JPanel(new java.awt.GridLayout(1, 2, 6, 0));
        pictures.add(plot);
        pictures.add(preview);
        JPanel buttons = new JPanel(new BorderLayout(6, 0));
        buttons.add(progress, BorderLayout.CENTER);
        JPanel right = new JPanel();
        right.add(run);
        right.add(cancel);
        buttons.add(right, BorderLayout.EAST);
        buttons.add(status, BorderLayout.SOUTH);
        run.addActionListener(e -> start());
        cancel.addActionListener(e -> { if (cancelled != null) cancelled.set(true); });

        JPanel all = new JPanel(new BorderLayout(6, 6));
        all.setBorder(BorderFactory.createEmptyBorder(8, 8, 8, 8));
        all.add(form, BorderLayout.NORTH);
        all.add(pictures, BorderLayout.CENTER);
        all.add(buttons, BorderLayout.SOUTH);
        setContentPane(all);
        pack();
        setLocationRelativeTo(owner);
    }

    private static JTextField field(String name, int columns) {
        JTextField f = new JTextField(columns);
        f.setName(name);
        return f;
    }

    private static void row(JPanel p, GridBagConstraints c, int y, String label, java.awt.Component a, java.awt.Component b) {
        c.gridy = y;
        c.gridx = 0;
        p.add(new JLabel(label), c);
        c.gridx = 1;
        p.add(a, c);
        c.gridx = 2;
        p.add(b, c);
    }

    private JButton browse(String name, boolean files, JTextField into) {
        JButton b = new JButton("Browse...");
        b.setName(name);
        b.addActionListener(e -> {
            JFileChooser ch = new JFileChooser(into.getText().isBlank() ? null : Path.of(into.getText()).toFile());
            ch.setFileSelectionMode(files ? JFileChooser.FILES_AND_DIRECTORIES : JFileChooser.DIRECTORIES_ONLY);
            if (ch.showOpenDialog(this) == JFileChooser.APPROVE_OPTION) {
                into.setText(ch.getSelectedFile().toString());
                if (files) showLights();
            }
        });
        return b;
    }

    /** Sets the fields as the designer would type them; for tests and the screenshots. */
    void fill(Path photos, String lightsFrom, String sphere, String pixel, Path out) {
        input.setText(photos.toString());
        lights.setSelectedItem(lightsFrom);
        sphereAt.setText(sphere == null ? "" : sphere);
        pixelMm.setText(pixel == null ? "" : pixel);
        outDir.setText(out.toString());
        showLights();
    }

    /**
     * Starts from an LP file opened outside the dialog (dropped on the window, or double-clicked on the desktop): its
     * lights, on the plot at once, and an output folder beside it unless one was already chosen.
     */
    void startFrom(Path lp) {
        input.setText(lp.toString());
        lights.setSelectedItem(FROM_LP);
        if (outDir.getText().isBlank()) outDir.setText(defaultOutput(lp).toString());
        showLights();
    }

    /** {@code NAME-capture} beside {@code NAME.lp}: never the photo folder itself, whose files are the inputs. */
    static Path defaultOutput(Path lp) {
        String name = lp.getFileName().toString();
        String stem = name.toLowerCase(java.util.Locale.ROOT).endsWith(".lp") ? name.substring(0, name.length() - 3) : name;
        return lp.toAbsolutePath().resolveSibling(stem + "-capture");
    }

    /** The LP file's lights on the plot, as soon as it is chosen; a bad file says so in the status line. */
    private void showLights() {
        plot.show(null);
        if (input.getText().isBlank()) return;
        try {
            CaptureJob.Plan plan = plan();
            plot.show(plan.knownLights());
            status.setText(plan.photos().size() + " photos" + (plan.lpLights() == null ? "; the lights come from the sphere" : ""));
        } catch (BadInputException e) {
            status.setText(e.getMessage());
        }
    }

    private CaptureJob.Plan plan() {
        CaptureJob.Sphere sphere = switch (String.valueOf(lights.getSelectedItem())) {
            case SPHERE_AUTO -> CaptureJob.Sphere.AUTO;
            case SPHERE_AT -> parseSphere(sphereAt.getText());
            default -> null;
        };
        Double mm = null;
        if (!pixelMm.getText().isBlank()) {
            try {
                mm = Double.parseDouble(pixelMm.getText().strip());
            } catch (NumberFormatException e) {
                throw new BadInputException("pixel size must be a number of mm, was \"" + pixelMm.getText() + "\"");
            }
        }
        Path out = outDir.getText().isBlank() ? null : Path.of(outDir.getText().strip());
        if (out == null) throw new BadInputException("choose an output folder for the capture");
        return CaptureJob.plan(Path.of(input.getText().strip()), CaptureJob.Settings.defaults().withSphere(sphere).withPixelMm(mm),
                new CaptureJob.Outputs(null, null, null, null, out));
    }

    private static CaptureJob.Sphere parseSphere(String text) {
        String[] f = text.split(",");
        try {
            if (f.length == 3) return CaptureJob.Sphere.at(Double.parseDouble(f[0].strip()), Double.parseDouble(f[1].strip()), Double.parseDouble(f[2].strip()));
        } catch (NumberFormatException e) {
            // the line below says what is wanted
        }
        throw new BadInputException("the sphere must be given as X,Y,R (centre and radius in pixels), was \"" + text + "\"");
    }

    private void start() {
        CaptureJob.Plan plan;
        try {
            plan = plan();
        } catch (BadInputException e) {
            ErrorDialogs.show(this, "capturing", e);
            return;
        }
        AtomicBoolean stop = new AtomicBoolean();
        cancelled = stop;
        run.setEnabled(false);
        cancel.setEnabled(true);
        progress.setValue(0);
        status.setText("Fitting " + plan.photos().size() + " photos...");
        worker = new SwingWorker<>() {
            @Override protected CaptureJob.Result doInBackground() {
                return CaptureJob.run(plan, (done, total) -> SwingUtilities.invokeLater(
                        () -> progress.setValue((int) (1000 * done / Math.max(1, total)))), stop::get);
            }

            @Override protected void done() {
                run.setEnabled(true);
                cancel.setEnabled(false);
                try {
                    CaptureJob.Result r = get();
                    progress.setValue(1000);
                    plot.show(r.lights());
                    BufferedImage n = NormalMapFiles.toImage(r.maps().normals(), YAxis.UP, 8);
                    int side = 200;
                    double s = Math.min(side / (double) n.getWidth(), side / (double) n.getHeight());
                    preview.setIcon(new ImageIcon(n.getScaledInstance((int) (n.getWidth() * s), (int) (n.getHeight() * s), Image.SCALE_SMOOTH)));
                    status.setText(String.format(Locale.ROOT, "Done in %.1f s; relief depth %.1f pixels%s", r.fitSeconds() + r.integrateSeconds() + r.writeSeconds(),
                            r.depthPixels(), r.depthMm() == null ? "" : String.format(Locale.ROOT, " (%.2f mm)", r.depthMm())));
                    open.accept(plan.outputs().outDir());
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                } catch (CancellationException e) {
                    status.setText("Cancelled; nothing written");
                } catch (ExecutionException e) {
                    if (e.getCause() instanceof CancellationException) {
                        status.setText("Cancelled; nothing written");
                        progress.setValue(0);
                    } else {
                        status.setText(" ");
                        ErrorDialogs.show(CaptureDialog.this, "capturing", e.getCause());
                    }
                }
            }
        };
        worker.execute();
    }

    /** Whether a capture is running. */
    boolean busy() { return worker != null && !worker.isDone(); }

    HemispherePlot plot() { return plot; }
    JLabel preview() { return preview; }
    JLabel status() { return status; }
}
