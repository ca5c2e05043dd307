package org.treps.ui;

import java.awt.BasicStroke;
import java.awt.BorderLayout;
import java.awt.Color;
import java.awt.Dimension;
import java.awt.FlowLayout;
import java.awt.Graphics;
import java.awt.Graphics2D;
import java.awt.Window;
import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import javax.swing.JButton;
import javax.swing.JComponent;
import javax.swing.JDialog;
import javax.swing.JFileChooser;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JScrollPane;
import javax.swing.Timer;
import org.treps.model.CameraSettings;
import org.treps.model.RoomLight;
import org.treps.track.Box;
import org.treps.model.CameraRig;
import org.treps.track.CameraSettingsFile;
import org.treps.track.HeadTracker;
import org.treps.track.roomlight.RoomLightMeter;
import org.treps.track.TrackedFrame;
import org.treps.track.TrackingEvent;

/**
 * The seed's calibration dialog: the live camera (or a replay) with the face box in red and the eye
 * window in green, every camera setting editable with immediate effect, "Set centre here", and the
 * detection time and frame rate. The settings are saved beside the GUI's when the dialog closes.
 */
final class CameraCalibrationDialog extends JDialog {
    private final Path settingsFile = UiSettings.cameraSettingsFile();
    private final JLabel rigCameras = new JLabel();
    private final javax.swing.JComboBox<String> cameraChoice = new javax.swing.JComboBox<>();
    private final RigEditing rig;
    private final FramePane frame = new FramePane();
    private final JLabel stats = new JLabel("Not started");
    private final CameraSettingsForm form;
    private final Timer refresh;
    private HeadTracker tracker;
    /** The room's light in the tracker's frames, drawn over them (docs/room-light.md). */
    private RoomLightMeter roomLight;
    private int lastFrameIndex = -1;
    private final javax.swing.JSpinner knownDistance = new javax.swing.JSpinner(new javax.swing.SpinnerNumberModel(2.0, 0.3, 10.0, 0.1));
    private long fpsStart;
    private int fpsFrames;
    private double fps;

    CameraCalibrationDialog(Window owner) {
        super(owner, "Camera calibration", ModalityType.MODELESS);
        setName("cameraDialog");
        rig = readRig(settingsFile);
        form = new CameraSettingsForm(rig.selectedSettings(), this::edited, stats::setText);
        stats.setName("cameraStats");
        JButton camera = button("startCamera", "Start camera", "Track the camera whose index is set below");
        camera.addActionListener(e -> start(HeadTracker.forCamera(form.value())));
        JButton replay = button("startReplay", "Replay...", "Track a recorded session: a folder of PNG frames or an MJPEG .avi");
        replay.addActionListener(e -> chooseReplay());
        JButton centre = button("setCentre", "Set centre here", "Take the current eye position as the centre: a visitor standing here sees the painting straight on");
        centre.addActionListener(e -> setCentreHere());
        knownDistance.setName("knownDistance");
        knownDistance.setEditor(new javax.swing.JSpinner.NumberEditor(knownDistance, "0.00"));
        knownDistance.setToolTipText("How far the visitor stands from the camera, in metres, when you calibrate the distance");
        JButton calibrate = button("calibrateDistance", "Calibrate distance",
                "A visitor stands at the distance set beside this button, facing the camera: the estimate is scaled to match it");
        calibrate.addActionListener(e -> calibrateDistance(((Number) knownDistance.getValue()).doubleValue()));
        cameraChoice.setName("cameraChoice");
        cameraChoice.setToolTipText("Which camera of the rig the form and Start camera are for (docs/head-tracking.md)");
        cameraChoice.addActionListener(e -> { if (cameraChoice.getSelectedIndex() >= 0) selectCamera(cameraChoice.getSelectedIndex()); });
        JButton addCamera = button("addCamera", "Add camera", "Another camera of the rig: set its index and measure its pose in the form");
        addCamera.addActionListener(e -> addCamera());
        JButton removeCamera = button("removeCamera", "Remove camera", "Remove the selected camera from the rig (not camera 0)");
        removeCamera.addActionListener(e -> removeCamera());
        JButton close = button("closeCamera", "Close", "Stop tracking, save the settings and close");
        close.addActionListener(e -> dispose());
        JPanel top = new JPanel(new FlowLayout(FlowLayout.LEFT));
        top.add(camera);
        top.add(replay);
        top.add(centre);
        top.add(FormLabel.of("at", knownDistance));
        top.add(knownDistance);
        top.add(new javax.swing.JLabel("m"));
        top.add(calibrate);
        top.add(stats);
        JPanel bottom = new JPanel(new BorderLayout());
        JPanel closing = new JPanel(new FlowLayout(FlowLayout.RIGHT));
        closing.add(close);
        rigCameras.setName("rigCameras");
        JPanel cameras = new JPanel(new FlowLayout(FlowLayout.LEFT));
        cameras.add(FormLabel.of("Camera", cameraChoice));
        cameras.add(cameraChoice);
        cameras.add(addCamera);
        cameras.add(removeCamera);
        cameras.add(rigCameras);
        refreshCameraChoice();
        bottom.add(cameras, BorderLayout.WEST);
        bottom.add(closing, BorderLayout.EAST);
        add(top, BorderLayout.NORTH);
        add(frame, BorderLayout.CENTER);
        JScrollPane side = new JScrollPane(form);
        side.setPreferredSize(new Dimension(340, 480));
        add(side, BorderLayout.EAST);
        add(bottom, BorderLayout.SOUTH);
        refresh = new Timer(33, e -> poll());
        pack();
        setLocationRelativeTo(owner);
    }

    /** The rig in the settings file; an unreadable file gives one camera at the defaults (and says so in the log). */
    private static RigEditing readRig(Path file) {
        try {
            return new RigEditing(CameraSettingsFile.load(file), CameraSettingsFile.loadRig(file));
        } catch (RuntimeException e) {
            UiLog.get().log(java.util.logging.Level.WARNING, "camera settings unreadable, using defaults", e);
            CameraSettings d = CameraSettings.defaults();
            return new RigEditing(d, CameraRig.single(d));
        }
    }

    /** A change in the form: the selected camera's own values or every camera's, then the running tracker. */
    private void edited(CameraSettings s) {
        rig.update(s);
        if (tracker != null) tracker.settings(rig.selectedSettings());
        rigCameras.setText(rig.describeSelected());
    }

    /** Shows and applies settings made here rather than in the form (centre, distance scale). */
    private void apply(CameraSettings s) {
        rig.update(s);
        form.show(rig.selectedSettings());
        if (tracker != null) tracker.settings(rig.selectedSettings());
    }

    void selectCamera(int i) {
        if (i == rig.selected()) return;
        stopTracker();
        rig.select(i);
        form.show(rig.selectedSettings());
        rigCameras.setText(rig.describeSelected());
        stats.setText("Camera " + i + " selected: start it or a replay of it");
    }

    void addCamera() {
        if (changeRig(rig::add)) stats.setText("Camera " + rig.selected() + " added: set its index and measure its pose");
    }

    void removeCamera() {
        if (changeRig(rig::removeSelected)) stats.setText("Camera " + rig.selected() + " selected");
    }

    /** Adds or removes a camera: the tracker of the old selection stops; a refusal is shown and changes nothing. */
    private boolean changeRig(Runnable change) {
        try {
            change.run();
        } catch (org.treps.model.BadInputException e) {
            stats.setText(e.getMessage());
            return false;
        }
        stopTracker();
        refreshCameraChoice();
        form.show(rig.selectedSettings());
        return true;
    }

    private void refreshCameraChoice() {
        int keep = rig.selected();
        javax.swing.DefaultComboBoxModel<String> m = new javax.swing.DefaultComboBoxModel<>();
        for (int i = 0; i < rig.size(); i++) m.addElement(i + " (index " + rig.camera(i).index() + ")");
        cameraChoice.setModel(m);
        cameraChoice.setSelectedIndex(keep);
        rigCameras.setText(rig.describeSelected());
    }

    /** The rig as edited so far. */
    CameraRig rig() { return rig.rig(); }

    private static JButton button(String name, String text, String tip) {
        JButton b = new JButton(text);
        b.setName(name);
        b.setToolTipText(tip);
        return b;
    }

    private void chooseReplay() {
        JFileChooser c = new JFileChooser();
        c.setName("chooser.replay");
        c.setFileSelectionMode(JFileChooser.FILES_AND_DIRECTORIES);
        if (c.showOpenDialog(this) == JFileChooser.APPROVE_OPTION) startReplay(c.getSelectedFile().toPath());
    }

    /** Tracks a recorded session at 15 frames a second, as a webcam would deliver it. */
    void startReplay(Path replay) {
        start(HeadTracker.forReplay(replay, 15, form.value()));
    }

    private void start(HeadTracker t) {
        stopTracker();
        tracker = t;
        tracker.keepFrames(true);
        // at the selected camera's pose, as its rings are drawn: a rig's turned camera sees its lamps where they are
        roomLight = RoomLightMeter.atPose(t::settings);
        tracker.addFrameListener(roomLight);
        tracker.addStopListener(reason -> javax.swing.SwingUtilities.invokeLater(() -> {
            if (reason != null) stats.setText(reason);
        }));
        lastFrameIndex = -1;
        fpsStart = System.nanoTime();
        fpsFrames = 0;
        stats.setText("Starting...");
        tracker.start();
        refresh.start();
    }

    private void poll() {
        if (tracker == null) return;
        TrackedFrame f = tracker.lastFrame();
        if (f == null || f.event().frameIndex() == lastFrameIndex) return;
        lastFrameIndex = f.event().frameIndex();
        fpsFrames++;
        double secs = (System.nanoTime() - fpsStart) / 1e9;
        if (secs >= 1) {
            fps = fpsFrames / secs;
            fpsFrames = 0;
            fpsStart = System.nanoTime();
        }
        frame.show(f, roomLight.latest(), tracker.settings());
        TrackingEvent ev = f.event();
        String where = Double.isNaN(ev.distanceM()) ? "" : String.format(Locale.ROOT, " at %.2f m", ev.distanceM());
        stats.setText(String.format(Locale.ROOT, "%s%s, detection %.1f ms, %.1f fps", ev.detected() ? "face found" : "no face",
                where, ev.detectionMillis(), fps));
    }

    /** The current eye point becomes the calibrated centre (in the frame as shown, mirrored or not). */
    void setCentreHere() {
        TrackingEvent ev = tracker == null ? null : tracker.latest();
        if (ev == null || !ev.detected() || ev.frameWidth() == 0) {
            stats.setText("No face in view: stand where a visitor should see the painting straight on, then try again");
            return;
        }
        apply(form.value().withCentre(clamp(ev.eye().x() / ev.frameWidth()), clamp(ev.eye().y() / ev.frameHeight())));
    }

    /**
     * A visitor stands {@code metres} from the camera: the distance scale becomes what makes the current estimate
     * read that. The estimate is already proportional to the true distance, so one known distance calibrates all.
     */
    void calibrateDistance(double metres) {
        TrackingEvent ev = tracker == null ? null : tracker.latest();
        if (ev == null || !ev.detected() || Double.isNaN(ev.distanceM())) {
            stats.setText("No face in view: stand facing the camera at the distance given, then try again");
            return;
        }
        CameraSettings now = tracker.settings();
        double scale = now.distanceScale() * metres / ev.distanceM();
        try {
            apply(form.value().with(CameraSettings.DISTANCE_SCALE, scale));
            stats.setText(String.format(Locale.ROOT, "Distance calibrated: scale %.3f", scale));
        } catch (org.treps.model.BadInputException e) {
            stats.setText(e.getMessage());
        }
    }

    private static double clamp(double v) { return Math.max(0, Math.min(1, v)); }

    CameraSettings settings() { return form.value(); }

    HeadTracker tracker() { return tracker; }

    /** The room light estimate the rings show, or null before one. */
    RoomLight roomLight() { return roomLight == null ? null : roomLight.latest(); }

    FramePane framePane() { return frame; }

    private void stopTracker() {
        refresh.stop();
        if (tracker != null) tracker.close();
        tracker = null;
    }

    @Override public void dispose() {
        stopTracker();
        try {
            CameraSettingsFile.save(rig.shared(), rig.rig(), settingsFile);
        } catch (RuntimeException e) {
            ErrorDialogs.show(getOwner(), "saving the camera settings", e);
        }
        super.dispose();
    }

    /** The camera image with the face box (red), eye window (green), eye point and centre. */
    static final class FramePane extends JComponent {
        private TrackedFrame current;
        private BufferedImage image;
        private List<RoomLightMarks.Mark> lamps = List.of();
        private RoomLight ambient;

        FramePane() {
            setName("cameraFrame");
            setPreferredSize(new Dimension(640, 480));
        }

        void show(TrackedFrame f, RoomLight light, CameraSettings settings) {
            current = f;
            image = PreviewImages.colour(f.image());
            lamps = light == null ? List.of() : RoomLightMarks.of(light, settings, f.image().width(), f.image().height(), f.event().mirrored());
            ambient = light;
            repaint();
        }

        TrackedFrame current() { return current; }

        /** The room's lamps as drawn on the frame shown. */
        List<RoomLightMarks.Mark> lamps() { return lamps; }

        /** What the pane draws, at the frame's own size (tests read the box colours from it). */
        BufferedImage rendered() {
            if (image == null) return null;
            BufferedImage out = new BufferedImage(image.getWidth(), image.getHeight(), BufferedImage.TYPE_INT_RGB);
            Graphics2D g = out.createGraphics();
            draw(g, 1);
            g.dispose();
            return out;
        }

        @Override protected void paintComponent(Graphics g0) {
            Graphics2D g = (Graphics2D) g0.create();
            g.setColor(Color.DARK_GRAY);
            g.fillRect(0, 0, getWidth(), getHeight());
            if (image != null) {
                double s = Math.min(getWidth() / (double) image.getWidth(), getHeight() / (double) image.getHeight());
                g.scale(s, s);
                draw(g, s);
            } else {
                g.setColor(Color.LIGHT_GRAY);
                g.drawString("Start the camera or a replay to see what the tracker sees", 20, getHeight() / 2);
            }
            g.dispose();
        }

        private void draw(Graphics2D g, double scale) {
            g.drawImage(image, 0, 0, null);
            TrackingEvent ev = current.event();
            // the face box is drawn wider so it still shows when the eye window covers it (scale factor 1)
            g.setStroke(new BasicStroke((float) (5 / scale)));
            box(g, ev.face(), Color.RED);
            g.setStroke(new BasicStroke((float) (2 / scale)));
            box(g, current.eyeWindow(), Color.GREEN);
            if (ev.detected()) {
                g.setColor(Color.YELLOW);
                int r = 4;
                g.fillOval((int) ev.eye().x() - r, (int) ev.eye().y() - r, 2 * r, 2 * r);
            }
            RoomLightMarks.draw(g, lamps, ambient, scale, image.getHeight());
        }

        private static void box(Graphics2D g, Box b, Color c) {
            if (b == null) return;
            g.setColor(c);
            g.drawRect((int) Math.round(b.x()), (int) Math.round(b.y()), (int) Math.round(b.width()), (int) Math.round(b.height()));
        }
    }
}
