package org.treps.track;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.treps.model.BadInputException;
import org.treps.model.CameraPose;
import org.treps.model.CameraRig;
import org.treps.model.CameraSettings;
import org.treps.model.CameraSettings.WindowSize;
import org.treps.model.RigCamera;

/** The list of cameras in the settings file: today's files are one camera, unchanged; poses are checked. */
class CameraRigFileTest {
    @TempDir Path tmp;

    /** A settings file as the release before several cameras wrote it (every key it had, none of the new ones). */
    private static final String OLD_FILE = """
            #TRePS head-tracking settings (docs/head-tracking.md)
            camera.index=1
            camera.windowSize=640x480
            camera.mirror=true
            camera.fovDegrees=72.0
            tracking.detector=blazeface-tiled
            tracking.size=40
            tracking.mode=find-biggest-object
            tracking.threshold=0
            eye.refine=true
            screen.widthM=0.6
            screen.cameraXM=0.05
            screen.cameraYM=0.2
            screen.cameraZM=0.03
            """;

    @Test void todaysFileIsOneCameraReadUnchanged() throws Exception {
        Path file = Files.writeString(tmp.resolve("camera.properties"), OLD_FILE);
        CameraSettings s = CameraSettingsFile.load(file);
        assertThat(s.cameraYawDegrees()).isZero();
        assertThat(s.cameraPitchDegrees()).isZero();
        CameraRig rig = CameraSettingsFile.loadRig(file);
        assertThat(rig.cameras()).containsExactly(new RigCamera(1, 72.0, WindowSize.W640x480, new CameraPose(0.05, 0.2, 0.03, 0, 0)));
        assertThat(CameraSettingsFile.loadRig(tmp.resolve("none.properties"))).isEqualTo(CameraRig.single(CameraSettings.defaults()));
    }

    @Test void severalCamerasRoundTrip() {
        CameraSettings s = CameraSettings.defaults().with(CameraSettings.CAMERA_YAW_DEGREES, -5.0);
        CameraRig rig = new CameraRig(List.of(RigCamera.of(s), new RigCamera(2, 70, WindowSize.W320x240, new CameraPose(-0.45, 0.36, 0.02, -40, -8)),
                new RigCamera(4, 70, WindowSize.W640x480, new CameraPose(0.45, 0.36, 0.02, 40, -8))));
        Path file = tmp.resolve("rig.properties");
        CameraSettingsFile.save(s, rig, file);
        assertThat(CameraSettingsFile.loadRig(file)).isEqualTo(rig);
        assertThat(CameraSettingsFile.load(file)).isEqualTo(s);
    }

    @Test void savingTheSingleCameraSettingsKeepsTheOtherCameras() {
        CameraSettings s = CameraSettings.defaults();
        CameraRig rig = new CameraRig(List.of(RigCamera.of(s), new RigCamera(2, 70, WindowSize.W320x240, new CameraPose(-0.45, 0.36, 0.02, -40, -8))));
        Path file = tmp.resolve("rig.properties");
        CameraSettingsFile.save(s, rig, file);
        CameraSettings edited = s.withThreshold(12).with(CameraSettings.CAMERA_YAW_DEGREES, 3.0);
        CameraSettingsFile.save(edited, file);   // as the calibration dialog does
        assertThat(CameraSettingsFile.load(file)).isEqualTo(edited);
        assertThat(CameraSettingsFile.loadRig(file)).isEqualTo(new CameraRig(List.of(RigCamera.of(edited), rig.get(1))));
    }

    @Test void theReplaysRigHasThreeCameras() {
        CameraRig rig = new MulticamReplay().rig;
        assertThat(rig.size()).isEqualTo(3);
        assertThat(rig.get(1).pose()).isEqualTo(new CameraPose(-0.45, 0.36, 0.02, -40, -8));
        assertThat(rig.get(2).fovDegrees()).isEqualTo(70);
    }

    @Test void badRigsGiveOneLineNamingTheFile() throws Exception {
        Path same = Files.writeString(tmp.resolve("same.properties"), "cameras.count=2\ncameras.1.xM=0\ncameras.1.yM=0.165\ncameras.1.zM=0.02\n");
        assertThatThrownBy(() -> CameraSettingsFile.loadRig(same)).isInstanceOf(BadInputException.class)
                .hasMessageContaining("same.properties").hasMessageContaining("cameras 0 and 1 have the same pose");
        Path away = Files.writeString(tmp.resolve("away.properties"), "cameras.count=2\ncameras.1.xM=0.5\ncameras.1.yawDegrees=120\n");
        assertThatThrownBy(() -> CameraSettingsFile.loadRig(away)).isInstanceOf(BadInputException.class)
                .hasMessageContaining("away.properties").hasMessageContaining("faces away from the room");
        Path typo = Files.writeString(tmp.resolve("typo.properties"), "cameras.count=2\ncameras.1.xm=0.5\n");
        assertThatThrownBy(() -> CameraSettingsFile.loadRig(typo)).isInstanceOf(BadInputException.class).hasMessageContaining("cameras.1.xm");
        Path count = Files.writeString(tmp.resolve("count.properties"), "cameras.count=two\n");
        assertThatThrownBy(() -> CameraSettingsFile.loadRig(count)).isInstanceOf(BadInputException.class).hasMessageContaining("cameras.count=two");
        Path fov = Files.writeString(tmp.resolve("fov.properties"), "cameras.count=2\ncameras.1.xM=0.5\ncameras.1.fovDegrees=200\n");
        assertThatThrownBy(() -> CameraSettingsFile.loadRig(fov)).isInstanceOf(BadInputException.class)
                .hasMessageContaining("fov.properties").hasMessageContaining("field of view 200");
    }
}
