package org.treps.ui;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.image.BufferedImage;
import java.nio.file.Path;
import org.assertj.swing.fixture.DialogFixture;
import org.junit.jupiter.api.Test;
import org.treps.model.CameraSettings;
import org.treps.model.RoomLight;
import org.treps.track.CameraSettingsFile;
import org.treps.track.PixelPoint;
import org.treps.track.roomlight.RigRoomScene;

class CameraDialogTest extends GuiTestBase {

    static Path replay(String name) throws Exception {
        return Path.of(CameraDialogTest.class.getResource("/track/" + name + "/0000.png").toURI()).getParent();
    }

    static boolean hasColour(BufferedImage img, int rgb) {
        for (int y = 0; y < img.getHeight(); y++)
            for (int x = 0; x < img.getWidth(); x++) if ((img.getRGB(x, y) & 0xffffff) == rgb) return true;
        return false;
    }

    @Test void replay_shows_face_and_eye_boxes_and_settings_apply_at_once() throws Exception {
        chooseMenu("menu.camera");
        DialogFixture dialog = window.dialog("cameraDialog");
        CameraCalibrationDialog d = onEdt(() -> main.actions().cameraDialog());
        Path moving = replay("moving");
        onEdt(() -> { d.startReplay(moving); return null; });
        waitFor("a frame with a face", () -> d.framePane().current() != null && d.framePane().current().event().detected(), 60);
        BufferedImage shown = onEdt(() -> d.framePane().rendered());
        assertThat(hasColour(shown, 0xff0000)).as("red face box").isTrue();
        assertThat(hasColour(shown, 0x00ff00)).as("green eye window").isTrue();
        dialog.label("cameraStats").requireText(java.util.regex.Pattern.compile(".*detection [0-9.]+ ms, [0-9.]+ fps"));

        setSpinner(dialog.spinner("camera.threshold"), 40);
        assertThat(onEdt(() -> d.tracker().settings().threshold())).isEqualTo(40);
        select(dialog.comboBox("camera.eye"), "LEFT");
        assertThat(onEdt(() -> d.tracker().settings().eye().name())).isEqualTo("LEFT");

        waitFor("a face to centre on", () -> d.tracker().latest().detected(), 30);
        press(dialog.button("setCentre"));
        var s = onEdt(d::settings);
        assertThat(s.centreX()).isBetween(0.0, 1.0).isNotEqualTo(0.5);
        assertThat(onEdt(() -> d.tracker().settings())).isEqualTo(s);

        press(dialog.button("closeCamera"));
        assertThat(CameraSettingsFile.load(UiSettings.configDir().resolve("camera.properties"))).isEqualTo(s);
    }

    @Test void the_dialog_lists_the_other_cameras_and_keeps_them() throws Exception {
        java.nio.file.Path file = UiSettings.configDir().resolve("camera.properties");
        java.nio.file.Files.createDirectories(file.getParent());
        java.nio.file.Files.writeString(file, "cameras.count=2\ncameras.1.index=3\ncameras.1.xM=0.45\ncameras.1.yawDegrees=40\n");
        chooseMenu("menu.camera");
        DialogFixture dialog = window.dialog("cameraDialog");
        dialog.label("rigCameras").requireText(java.util.regex.Pattern.compile("Camera 0 of 2: index 0 at .*"));
        setSpinner(dialog.spinner("camera.threshold"), 30);
        press(dialog.button("closeCamera"));
        assertThat(CameraSettingsFile.load(file).threshold()).isEqualTo(30);
        assertThat(CameraSettingsFile.loadRig(file).size()).isEqualTo(2);
        assertThat(CameraSettingsFile.loadRig(file).get(1).index()).isEqualTo(3);
    }

    /** Every camera of the rig is edited in the same form: its own values to it, the others to all of them. */
    @Test void each_camera_of_the_rig_is_calibrated_in_the_dialog() throws Exception {
        java.nio.file.Path file = UiSettings.configDir().resolve("camera.properties");
        java.nio.file.Files.createDirectories(file.getParent());
        java.nio.file.Files.writeString(file, "cameras.count=2\ncameras.1.index=3\ncameras.1.xM=0.45\ncameras.1.yawDegrees=40\n");
        chooseMenu("menu.camera");
        DialogFixture dialog = window.dialog("cameraDialog");
        CameraCalibrationDialog d = onEdt(() -> main.actions().cameraDialog());
        dialog.comboBox("cameraChoice").requireItemCount(2);
        select(dialog.comboBox("cameraChoice"), "1 (index 3)");
        dialog.spinner("camera.cameraIndex").requireValue(3);
        dialog.spinner("camera.cameraYawDegrees").requireValue(40.0);
        setSpinner(dialog.spinner("camera.fovDegrees"), 70.0);
        setSpinner(dialog.spinner("camera.threshold"), 25);   // shared: camera 0 gets it too
        // camera 1 moved onto camera 0's pose is refused and keeps where it was
        CameraSettings zero = onEdt(() -> d.rig().get(0).applyTo(d.settings()));
        setSpinner(dialog.spinner("camera.cameraXM"), zero.cameraXM());
        setSpinner(dialog.spinner("camera.cameraYM"), zero.cameraYM());
        setSpinner(dialog.spinner("camera.cameraZM"), zero.cameraZM());
        setSpinner(dialog.spinner("camera.cameraYawDegrees"), zero.cameraYawDegrees());
        assertThat(onEdt(() -> d.rig().get(1).pose().xM())).isEqualTo(zero.cameraXM());
        assertThat(onEdt(() -> d.rig().get(1).pose().yawDegrees())).as("the same pose as camera 0 refused").isEqualTo(40.0);
        dialog.label("cameraStats").requireText(java.util.regex.Pattern.compile(".*same pose.*"));
        dialog.spinner("camera.cameraYawDegrees").requireValue(40.0);
        press(dialog.button("addCamera"));
        dialog.comboBox("cameraChoice").requireItemCount(3);
        assertThat(onEdt(() -> d.rig().get(2).index())).as("the next free device").isEqualTo(4);
        press(dialog.button("removeCamera"));
        dialog.comboBox("cameraChoice").requireItemCount(2);
        press(dialog.button("closeCamera"));
        var saved = CameraSettingsFile.loadRig(file);
        assertThat(saved.size()).isEqualTo(2);
        assertThat(saved.get(1).fovDegrees()).isEqualTo(70.0);
        assertThat(saved.get(0).fovDegrees()).as("camera 0 keeps its own field of view").isEqualTo(60.0);
        assertThat(CameraSettingsFile.load(file).threshold()).isEqualTo(25);
    }

    /** The Blender room of src/test/resources/roomlight: the estimate drawn where the lamps are, strongest first. */
    @Test void the_room_light_estimate_is_drawn_on_the_live_frame() throws Exception {
        chooseMenu("menu.camera");
        CameraCalibrationDialog d = onEdt(() -> main.actions().cameraDialog());
        Path room = java.nio.file.Files.createTempDirectory("treps-room");
        try {
            for (int i = 0; i < 6; i++)
                java.nio.file.Files.copy(Path.of("src/test/resources/roomlight/all_on_" + i % 3 + ".png"), room.resolve("000" + i + ".png"));
            onEdt(() -> { d.startReplay(room); return null; });
            waitFor("three lamps drawn", () -> d.framePane().lamps().size() == 3, 60);
            var s = onEdt(d::settings);
            // the warm lamp (make_room.py: 1.2, 0.8, 4 m, seen from the painting's centre through 60 degrees): its
            // pixel in the frame the camera gives, mirrored as the dialog shows it by default
            double f = 160 / Math.tan(Math.toRadians(30)), u = 160 - f * 1.2 / 3.99, v = 120 - f * 0.8 / 3.99;
            if (s.mirror()) u = 320 - u;
            var warm = d.framePane().lamps().get(0);
            assertThat(Math.hypot(warm.x() - u, warm.y() - v)).as("the first ring on the warm lamp").isLessThan(3);
            assertThat(warm.rgb() >> 16 & 0xff).as("a warm ring: red above blue").isGreaterThan((warm.rgb() & 0xff) + 60);
            BufferedImage shown = onEdt(() -> d.framePane().rendered());
            java.nio.file.Files.createDirectories(Path.of("target"));
            javax.imageio.ImageIO.write(shown, "png", Path.of("target/room-light-dialog.png").toFile());   // to look at
            int ringX = (int) Math.round(warm.x() + warm.radius()), ringY = (int) Math.round(warm.y());
            boolean ring = false;
            for (int dx = -1; dx <= 1; dx++) ring |= (shown.getRGB(ringX + dx, ringY) & 0xffffff) == warm.rgb();
            assertThat(ring).as("the ring drawn in the lamp's colour").isTrue();
        } finally {
            press(window.dialog("cameraDialog").button("closeCamera"));
            try (var files = java.nio.file.Files.list(room)) { for (Path p : files.toList()) java.nio.file.Files.delete(p); }
            java.nio.file.Files.delete(room);
        }
    }

    /**
     * A rig's camera turned 40 degrees left (RigRoomScene: the arc rig's camera 1) selected: the estimate is the room's
     * as that camera's pose puts it, and its ring lands on the lamp in that camera's own frame.
     */
    @Test void a_turned_rig_cameras_ring_lands_on_its_lamp() throws Exception {
        Path file = UiSettings.configDir().resolve("camera.properties");
        java.nio.file.Files.createDirectories(file.getParent());
        java.nio.file.Files.copy(RigRoomScene.RIG, file, java.nio.file.StandardCopyOption.REPLACE_EXISTING);
        var rig = RigRoomScene.rig();
        Path room = java.nio.file.Files.createTempDirectory("treps-rig-room");
        try {
            org.opencv.core.Mat frame = RigRoomScene.frame(rig, 1, 18);
            for (int i = 0; i < 6; i++) org.opencv.imgcodecs.Imgcodecs.imwrite(room.resolve("000" + i + ".png").toString(), frame);
            frame.release();
            chooseMenu("menu.camera");
            DialogFixture dialog = window.dialog("cameraDialog");
            CameraCalibrationDialog d = onEdt(() -> main.actions().cameraDialog());
            String second = java.util.Arrays.stream(dialog.comboBox("cameraChoice").contents()).filter(c -> c.startsWith("1 ")).findFirst().orElseThrow();
            select(dialog.comboBox("cameraChoice"), second);
            dialog.spinner("camera.cameraYawDegrees").requireValue(-40.0);
            onEdt(() -> { d.startReplay(room); return null; });
            RigRoomScene.Lamp left = RigRoomScene.LEFT;
            waitFor("the left lamp in its direction", () -> d.roomLight() != null
                    && d.roomLight().lamps().stream().anyMatch(l -> left.degreesTo(l) < 5), 60);
            RoomLight light = d.roomLight();
            int k = light.lamps().indexOf(light.lamps().stream().min(java.util.Comparator.comparingDouble(left::degreesTo)).orElseThrow());
            waitFor("its ring drawn", () -> d.framePane().lamps().stream().anyMatch(m -> m.rank() == k + 1), 30);
            var ring = d.framePane().lamps().stream().filter(m -> m.rank() == k + 1).findFirst().orElseThrow();
            PixelPoint truth = RigRoomScene.pixel(rig.get(1), left);   // the rig file's frames are not mirrored
            assertThat(onEdt(() -> d.framePane().current().event().mirrored())).isFalse();
            double off = Math.hypot(ring.x() - truth.x(), ring.y() - truth.y());
            java.nio.file.Files.writeString(Path.of("target/room-light-rig-dialog.txt"), String.format(java.util.Locale.ROOT,
                    "camera 1 (yaw -40): the left lamp %.2f degrees off its direction, its ring %.2f px off its pixel%n",
                    left.degreesTo(light.lamps().get(k)), off));   // the figures docs/room-light.md quotes
            assertThat(off).as("the ring on the lamp, px").isLessThan(3);
        } finally {
            press(window.dialog("cameraDialog").button("closeCamera"));
            try (var files = java.nio.file.Files.list(room)) { for (Path p : files.toList()) java.nio.file.Files.delete(p); }
            java.nio.file.Files.delete(room);
        }
    }

    @Test void the_dialog_shows_the_distance_live_and_one_known_distance_calibrates_it() throws Exception {
        chooseMenu("menu.camera");
        DialogFixture dialog = window.dialog("cameraDialog");
        CameraCalibrationDialog d = onEdt(() -> main.actions().cameraDialog());
        Path still = replay("still");   // a still head: one distance all along
        onEdt(() -> { d.startReplay(still); return null; });
        waitFor("a face with a distance", () -> d.tracker() != null && d.tracker().latest().detected()
                && !Double.isNaN(d.tracker().latest().distanceM()), 60);
        // the label follows the tracker on the event thread, a moment after the event
        waitFor("the distance on the label", () -> dialog.label("cameraStats").target().getText().matches("face found at [0-9.]+ m, detection .*"), 30);
        double before = d.tracker().latest().distanceM();
        // set on the event thread and pressed through the button: the robot's typing and clicks get lost under load
        onEdt(() -> { dialog.spinner("knownDistance").target().setValue(2.5); return null; });
        press(dialog.button("calibrateDistance"));
        double scale = onEdt(() -> d.settings().distanceScale());
        assertThat(scale).isCloseTo(2.5 / before, org.assertj.core.data.Percentage.withPercentage(10));
        assertThat(onEdt(() -> d.tracker().settings().distanceScale())).isEqualTo(scale);
        int calibratedAt = d.tracker().latest().frameIndex();
        waitFor("a later frame", () -> d.tracker().latest().frameIndex() > calibratedAt + 5, 30);
        assertThat(d.tracker().latest().distanceM()).isCloseTo(2.5, org.assertj.core.data.Percentage.withPercentage(10));
        press(dialog.button("closeCamera"));
        assertThat(CameraSettingsFile.load(UiSettings.configDir().resolve("camera.properties")).distanceScale()).isEqualTo(scale);
    }
}
