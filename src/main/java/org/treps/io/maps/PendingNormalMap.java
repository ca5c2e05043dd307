package org.treps.io.maps;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.FutureTask;
import org.treps.io.AtomicFiles;
import org.treps.io.InputFiles;
import org.treps.io.PngEncoder;
import org.treps.model.NormalMap;
import org.treps.model.YAxis;

/**
 * A normal map whose PNG is being encoded on a thread of its own, into memory, while the caller writes
 * something else (the height map): {@link #write()} then puts it in place. Nothing reaches the disk
 * before {@code write()}, so a failure of the caller's write in between leaves no normal map behind,
 * as when the two are written one after the other. Made by {@link NormalMapFiles#encodeAhead}.
 */
public final class PendingNormalMap {
    /** Maps larger than this are not encoded ahead: their PNG would sit in memory until written. */
    static final long ENCODE_AHEAD_MAX_PIXELS = 4096L * 4096;

    private final NormalMap map;
    private final Path target;
    private final YAxis y;
    private final int bits;
    private final Path[] inputs;
    /** Null when the map is written the plain way (not a PNG, a bad depth, too large). */
    private final FutureTask<byte[]> png;

    PendingNormalMap(NormalMap map, Path target, YAxis y, int bits, Path[] inputs) {
        this.map = map;
        this.target = target;
        this.y = y;
        this.bits = bits;
        this.inputs = inputs.clone();
        boolean ahead = (bits == 8 || bits == 16) && MapFormat.of(target) == MapFormat.PNG
                && (long) map.width() * map.height() <= ENCODE_AHEAD_MAX_PIXELS;
        if (!ahead) {
            png = null;
            return;
        }
        png = new FutureTask<>(() -> {
            ByteArrayOutputStream out = new ByteArrayOutputStream(1 << 20);
            PngEncoder.write(bits == 16 ? NormalMapPixels.pngPixels16(map, y) : NormalMapPixels.pngPixels(map, y),
                    NormalMapConvention.text(y), out);
            return out.toByteArray();
        });
        Thread t = new Thread(png, "treps-normal-map-encoder");
        t.setDaemon(true);
        t.start();
    }

    /** Writes the map to its target, atomically, with the same checks and errors as {@link NormalMapFiles#write}. */
    public void write() {
        if (png == null) {
            NormalMapFiles.write(map, target, y, bits, inputs);
            return;
        }
        byte[] bytes = join(png);
        InputFiles.of(inputs).refuse(target);
        AtomicFiles.write(target, temp -> Files.write(temp, bytes), inputs);
    }

    /** Stops waiting for the encoder; the map is not written. */
    public void discard() {
        if (png != null) png.cancel(true);
    }

    private static byte[] join(FutureTask<byte[]> task) {
        try {
            return task.get();
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IllegalStateException("interrupted while encoding a normal map", e);
        } catch (ExecutionException e) {
            Throwable c = e.getCause();
            if (c instanceof RuntimeException r) throw r;
            if (c instanceof Error err) throw err;
            throw new UncheckedIOException(c instanceof IOException io ? io : new IOException(c));
        }
    }
}
