package org.treps.track;

import java.io.IOException;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import org.opencv.imgcodecs.Imgcodecs;
import org.treps.model.BadInputException;

/**
 * Saves frames as a replayable image sequence: DIR/0000.png, 0001.png, ... and DIR/timestamps.csv (frame, seconds
 * since the first frame). Refuses a folder that already holds frames, so a recording is never overwritten.
 */
public final class FrameRecorder implements Recorder {
    private final Path folder;
    private final Writer times;
    private long firstNanos = -1;
    private int count;

    public FrameRecorder(Path folder) {
        this.folder = folder;
        try {
            Files.createDirectories(folder);
            if (Files.exists(folder.resolve("0000.png")) || Files.exists(folder.resolve("timestamps.csv")))
                throw new BadInputException(folder, "already holds a recording; choose an empty folder");
            times = Files.newBufferedWriter(folder.resolve("timestamps.csv"), StandardCharsets.UTF_8);
            times.write("frame,time_s\n");
        } catch (IOException e) {
            throw new BadInputException(folder, "cannot create recording folder: " + e.getMessage(), e);
        }
    }

    /** Writes one frame; the frame is not modified. */
    @Override public void write(Frame frame) {
        if (firstNanos < 0) firstNanos = frame.timestampNanos();
        Path file = folder.resolve(String.format(Locale.ROOT, "%04d.png", count));
        if (!Imgcodecs.imwrite(file.toString(), frame.image())) throw new BadInputException(file, "cannot write frame");
        try {
            times.write(String.format(Locale.ROOT, "%d,%.4f%n", count, (frame.timestampNanos() - firstNanos) / 1e9));
        } catch (IOException e) {
            throw new BadInputException(folder.resolve("timestamps.csv"), "cannot write: " + e.getMessage(), e);
        }
        count++;
    }

    @Override public int frameCount() { return count; }

    /** The mean frame rate of the recording so far, for replaying it at the same pace. */
    @Override public double fps(long lastNanos) {
        return count < 2 ? 30 : (count - 1) / ((lastNanos - firstNanos) / 1e9);
    }

    @Override public void close() {
        try {
            times.close();
        } catch (IOException e) {
            throw new BadInputException(folder.resolve("timestamps.csv"), "cannot write: " + e.getMessage(), e);
        }
    }
}
