package org.treps.cli;

import java.nio.file.Path;
import java.util.Locale;
import java.util.concurrent.Callable;
import org.treps.model.CameraSettings;
import org.treps.model.CameraSettings.WindowSize;
import org.treps.track.CameraSettingsFile;
import org.treps.track.FrameRecorder;
import org.treps.track.FrameSource;
import org.treps.track.FrameSources;
import org.treps.track.TrackingRun;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

/** {@code treps record}: saves a camera session as PNG frames with timestamps, for replay with {@code treps track --replay}. */
@Command(name = "record", mixinStandardHelpOptions = true,
        description = "Record a camera session as DIR/0000.png ... plus DIR/timestamps.csv, for later replay.")
final class RecordCommand implements Callable<Integer> {
    @Option(names = "--camera", paramLabel = "N", required = true, description = "camera index (0 = first camera)") int camera;

    @Option(names = "--out", paramLabel = "DIR", required = true, description = "an empty or new folder") Path out;

    @Option(names = "--seconds", paramLabel = "S", defaultValue = "10", description = "how long to record (default 10)") double seconds;

    @Option(names = "--size", paramLabel = "WxH", description = "640x480, 320x240 or 160x120 (default: from the settings file)") String size;

    @Override public Integer call() {
        CameraSettings s = CameraSettingsFile.load(CameraSettingsFile.defaultPath()).withCameraIndex(camera);
        if (size != null) s = s.withWindowSize(WindowSize.parse(size));
        boolean console = System.console() != null;
        double fps;
        int frames;
        try (FrameSource source = FrameSources.camera(s); FrameRecorder recorder = new FrameRecorder(out)) {
            fps = TrackingRun.record(source, recorder, seconds, n -> {
                if (console && n % 10 == 0) System.err.printf(Locale.ROOT, "\rrecorded %d frames", n);
            });
            frames = recorder.frameCount();
        }
        if (console) System.err.println();
        System.out.printf(Locale.ROOT, "recorded %d frames at %.1f fps to %s; replay with: treps track --replay %s%n",
                frames, fps, out, out);
        return Main.OK;
    }
}
