package org.treps.kiosk;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import java.util.function.BooleanSupplier;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.treps.model.CameraSettings;
import org.treps.model.NormalMap;
import org.treps.model.RgbaImage;
import org.treps.model.RoomLight;
import org.treps.render.Light;
import org.treps.render.Lighting;
import org.treps.render.RoomLighting;
import org.treps.render.Shading;
import org.treps.render.reference.ReferenceRenderer;
import org.treps.render.viewer.CanvasViewer;
import org.treps.render.viewer.Canvases;
import org.treps.render.viewer.Viewers;
import org.treps.track.FrameSources;
import org.treps.track.HeadTracker;

/**
 * The kiosk's room light end to end: the real tracker replays the Blender room (src/test/resources/roomlight) in
 * real time into a real off-screen Java 3D viewer of a ridge. With the room light on, the canvas is lit from the
 * strongest lamp's side: the warm lamp at the image's left is at the painting's right, so the ridge's right flank is
 * the lit one, in the viewer and in the CPU reference under the same lighting; once the warm lamp is switched off,
 * the green lamp at the image's right leads and the left flank is lit. Off again, the user's light comes back.
 */
class RoomLightKioskTest {
    private static final int W = 64, H = 32;
    @TempDir Path dir;

    /** Renders frames until {@code condition} holds. */
    private static void renderUntil(CanvasViewer viewer, BooleanSupplier condition, double seconds, String what) {
        long end = System.nanoTime() + (long) (seconds * 1e9);
        while (!condition.getAsBoolean()) {
            assertThat(viewer.renderOffScreen()).isNotNull();
            if (System.nanoTime() > end) throw new AssertionError("not within " + seconds + " s: " + what);
        }
    }

    /** A roof ridge down the middle, 45 degrees each way: the left half faces left, the right half right. */
    private static NormalMap ridge() {
        NormalMap n = NormalMap.flat(W, H);
        float s = (float) Math.sqrt(0.5), z = s;
        for (int y = 0; y < H; y++) for (int x = 0; x < W; x++) n.set(x, y, x < W / 2 ? -s : s, 0, z);
        return n;
    }

    /** Mean grey of the right flank minus the left, away from the ridge line and the edges. */
    private static double rightMinusLeft(java.util.function.IntBinaryOperator grey) {
        double left = 0, right = 0;
        int n = 0;
        for (int y = 4; y < H - 4; y++)
            for (int x = 4; x < W / 2 - 4; x++, n++) {
                left += grey.applyAsInt(x, y);
                right += grey.applyAsInt(W - 1 - x, y);
            }
        return (right - left) / n;
    }

    private static int grey(int rgb) { return ((rgb >> 16 & 0xFF) + (rgb >> 8 & 0xFF) + (rgb & 0xFF)) / 3; }

    private static double viewerSide(CanvasViewer viewer) {
        BufferedImage img = viewer.renderOffScreen();
        return rightMinusLeft((x, y) -> grey(img.getRGB(x, y)));
    }

    private static double referenceSide(RgbaImage colour, NormalMap normals, Lighting l) {
        RgbaImage img = ReferenceRenderer.render(colour, normals, Shading.PHONG, l);
        return rightMinusLeft((x, y) -> grey(img.argb(x, y)));
    }

    @Test void theCanvasIsLitFromTheStrongestLampsSide() throws Exception {
        Assumptions.assumeTrue(Canvases.displayAvailable(), "Java 3D needs an X display (run under xvfb-run)");
        // 3 s with all three lamps, then 3 s with the warm one off, looped at 10 frames a second
        Path frames = Files.createDirectories(dir.resolve("room"));
        for (int i = 0; i < 60; i++)
            Files.copy(Path.of("src/test/resources/roomlight", (i < 30 ? "all_on_" + i % 3 : "warm_off_" + i % 2) + ".png"),
                    frames.resolve(String.format(Locale.ROOT, "%04d.png", i)));
        CameraSettings camera = CameraSettings.defaults().with(CameraSettings.FOV_DEGREES, 60.0).with(CameraSettings.CAMERA_X_M, 0.0)
                .with(CameraSettings.CAMERA_Y_M, 0.0).with(CameraSettings.CAMERA_Z_M, 0.01);
        int[] px = new int[W * H];
        java.util.Arrays.fill(px, 0xff909090);   // dark enough that three lamps and the ambient do not clip it
        RgbaImage colour = new RgbaImage(W, H, px);
        NormalMap normals = ridge();
        // the user's light straight in front: it lights both flanks alike
        Lighting user = RoomLighting.withSlots(Lighting.defaults().withLight(new Light(0, 0, 1, 1, 1, 1, true)), RoomLight.MAX_LAMPS);
        try (CanvasViewer viewer = Viewers.create(Shading.PHONG, Canvases.offScreen(W, H), colour, normals, user);
             HeadTracker tracker = new HeadTracker(() -> FrameSources.loopedReplay(frames, 10), camera)) {
            KioskRoomLight.attach(viewer, tracker, true);
            tracker.start();
            assertThat(Math.abs(viewerSide(viewer))).as("before any frame: the user's light, both flanks alike").isLessThan(2);

            // the warm lamp leads: it is at the image's left, so at the painting's right
            renderUntil(viewer, () -> leads(viewer, 1), 20, "the warm lamp lights the canvas");
            Lighting warm = viewer.lighting();
            double warmReference = referenceSide(colour, normals, warm), warmViewer = viewerSide(viewer);
            assertThat(degrees(warm.light(), 1.2, 0.8, 4.0 - 0.01)).as("towards the warm lamp (make_room.py)").isLessThan(5);
            assertThat(warmReference).as("CPU reference: the right flank is lit").isGreaterThan(5);
            assertThat(warmViewer).as("Java 3D: the right flank is lit").isGreaterThan(5);

            // switched off, it leaves; the green lamp at the image's right leads and lights the left flank
            renderUntil(viewer, () -> leads(viewer, -1), 20, "the green lamp lights the canvas");
            Lighting green = viewer.lighting();
            double greenReference = referenceSide(colour, normals, green), greenViewer = viewerSide(viewer);
            Files.createDirectories(Path.of("target"));
            Files.writeString(Path.of("target/room-light-ridge.txt"), String.format(Locale.ROOT,
                    "right flank minus left, grey levels: warm lamp leads %.1f (reference) %.1f (Java 3D); green lamp leads %.1f / %.1f%n",
                    warmReference, warmViewer, greenReference, greenViewer));
            assertThat(degrees(green.light(), -0.5, -0.3, 3.5 - 0.01)).as("towards the green lamp").isLessThan(5);
            assertThat(greenReference).as("CPU reference: the left flank is lit").isLessThan(-5);
            assertThat(greenViewer).as("Java 3D: the left flank is lit").isLessThan(-5);

            viewer.roomLight().setOn(false);
            assertThat(viewer.lighting().lights()).as("off: the user's lights again").isEqualTo(user.lights());
        }
    }

    private static double degrees(Light l, double x, double y, double z) {
        double len = Math.sqrt(x * x + y * y + z * z);
        return Math.toDegrees(Math.acos((l.x() * x + l.y() * y + l.z() * z) / len));
    }

    /** Whether the viewer's first light comes from the painting's right (+1) or left (-1) and is the room's. */
    private static boolean leads(CanvasViewer viewer, int side) {
        Light l = viewer.lighting().light();
        return l.directional() && l.x() * side > 0.1 && viewer.roomLight().estimate() != null;
    }
}
