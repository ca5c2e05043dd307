package org.treps.cli;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import java.util.concurrent.Callable;
import java.util.function.Consumer;
import org.treps.io.AtomicFiles;
import org.treps.model.BadInputException;
import org.treps.model.CameraSettings;
import org.treps.model.CameraSettings.WindowSize;
import org.treps.track.AviRecorder;
import org.treps.track.CameraSettingsFile;
import org.treps.track.FrameRecorder;
import org.treps.track.FrameSource;
import org.treps.track.FrameSources;
import org.treps.track.TrackingRun;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

/** {@code treps record}: saves a camera session as PNG frames with timestamps or as an MJPEG .avi, for replay with {@code treps track --replay}. */
@Command(name = "record", mixinStandardHelpOptions = true,
        description = {"Record a camera session for later replay: as DIR/0000.png ... plus DIR/timestamps.csv (--format png),",
                "or as one MJPEG video OUT.avi (--format avi; a fixed frame rate, so uneven camera timing is not kept)."})
final class RecordCommand implements Callable<Integer> {
    @Option(names = "--camera", paramLabel = "N", required = true, description = "camera index (0 = first camera); repeat to record several"
            + " cameras in step, into OUT/cam0, OUT/cam1, ... with shared timestamps") java.util.List<Integer> cameras;

    @Option(names = "--out", paramLabel = "DIR|OUT.avi", required = true, description = "png: an empty or new folder; avi: a new file") Path out;

    enum Format { png, avi }

    @Option(names = "--format", paramLabel = "png|avi", defaultValue = "png", description = "PNG sequence or MJPEG .avi (default ${DEFAULT-VALUE})") Format format;

    @Option(names = "--fps", paramLabel = "F", defaultValue = "30", description = "avi: the frame rate written into the file (default ${DEFAULT-VALUE})") double fps;

    @Option(names = "--seconds", paramLabel = "S", defaultValue = "10", description = "how long to record (default 10)") double seconds;

    @Option(names = "--size", paramLabel = "WxH", description = "640x480, 320x240 or 160x120 (default: from the settings file)") String size;

    @Override public Integer call() {
        if (cameras.size() > 1) return inStep();
        int camera = cameras.get(0);
        CameraSettings s = CameraSettingsFile.load(CameraSettingsFile.defaultPath()).withCameraIndex(camera);
        if (size != null) s = s.withWindowSize(WindowSize.parse(size));
        if (format == Format.avi) {
            if (!out.getFileName().toString().toLowerCase(Locale.ROOT).endsWith(".avi"))
                throw new BadInputException(out, "an MJPEG recording needs a name ending in .avi");
            if (Files.exists(out)) throw new BadInputException(out, "already exists; a recording is never overwritten, choose a new name");
        }
        boolean console = System.console() != null && !Verbosity.quiet;
        Consumer<Integer> progress = n -> {
            if (console && n % 10 == 0) System.err.printf(Locale.ROOT, "\rrecorded %d frames", n);
        };
        double[] rate = new double[1];
        int[] frames = new int[1];
        try (FrameSource source = FrameSources.camera(s)) {
            if (format == Format.png) {
                try (FrameRecorder recorder = new FrameRecorder(out)) {
                    rate[0] = TrackingRun.record(source, recorder, seconds, progress);
                    frames[0] = recorder.frameCount();
                }
            } else {
                // the camera is open before any file exists, so a missing camera leaves nothing behind
                AtomicFiles.write(out, temp -> {
                    try (AviRecorder recorder = new AviRecorder(temp, fps, 90)) {
                        rate[0] = TrackingRun.record(source, recorder, seconds, progress);
                        frames[0] = recorder.frameCount();
                    }
                });
            }
        }
        if (console) System.err.println();
        System.out.printf(Locale.ROOT, "recorded %d frames at %.1f fps to %s; replay with: treps track --replay %s%n",
                frames[0], rate[0], out, out);
        if (format == Format.avi && frames[0] > 1 && Math.abs(rate[0] - fps) > 0.1 * fps)
            System.err.printf(Locale.ROOT, "treps: the camera delivered %.1f fps but the video plays at %.1f; record again with --fps %.0f%n",
                    rate[0], fps, rate[0]);
        return Main.OK;
    }

    /** Several cameras: a PNG folder each under OUT, all with the first camera's timestamps. */
    private int inStep() {
        if (cameras.stream().distinct().count() < cameras.size())
            throw new BadInputException("--camera " + cameras + " names a camera twice");
        if (format != Format.png) throw new BadInputException(out, "several cameras record as PNG folders (--format png), one per camera");
        CameraSettings s = CameraSettingsFile.load(CameraSettingsFile.defaultPath());
        if (size != null) s = s.withWindowSize(WindowSize.parse(size));
        java.util.List<FrameSource> sources = new java.util.ArrayList<>();
        java.util.List<FrameRecorder> recorders = new java.util.ArrayList<>();
        double spread;
        try {
            // every camera is open before any folder is made, so a missing camera leaves nothing behind
            for (int c : cameras) sources.add(FrameSources.camera(s.withCameraIndex(c)));
            for (int i = 0; i < cameras.size(); i++) recorders.add(new FrameRecorder(out.resolve("cam" + i)));
            spread = TrackingRun.recordInStep(sources, recorders, seconds, n -> {});
        } finally {
            for (FrameRecorder r : recorders) r.close();
            for (FrameSource src : sources) src.close();
        }
        int frames = recorders.get(0).frameCount();
        StringBuilder replay = new StringBuilder();
        for (int i = 0; i < cameras.size(); i++) replay.append(" --replay ").append(out.resolve("cam" + i));
        System.out.printf(Locale.ROOT, "recorded %d frames from each of %d cameras to %s (captures at most %.0f ms apart); replay with: treps track%s%n",
                frames, cameras.size(), out, spread * 1000, replay);
        return Main.OK;
    }
}
