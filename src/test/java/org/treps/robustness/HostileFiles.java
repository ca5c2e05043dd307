package org.treps.robustness;

import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import org.treps.io.ImageFiles;
import org.treps.model.RgbaImage;

/**
 * Lays out hostile fixtures from the classpath: a stroke file becomes painting.xml in a folder with an 8x6
 * painting.png and a 64x64 strokes-0.png, beside files outside the folder that an escaping name would reach.
 * Placeholders: FIFO becomes the path of a named pipe (a read of it blocks), HUGE a very long value, and
 * fixtures named *utf16* are re-encoded as UTF-16LE with a byte-order mark.
 */
final class HostileFiles {
    static final int HUGE_STROKE_CHARS = 8_000_000, HUGE_CHAIN_CHARS = 900_000;

    private HostileFiles() {}

    static byte[] resource(String path) {
        try (InputStream in = HostileFiles.class.getResourceAsStream(path)) {
            if (in == null) throw new IllegalArgumentException("no test resource " + path);
            return in.readAllBytes();
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /** The fixture's bytes with the placeholders filled in. */
    static byte[] prepare(String path, Path fifo, int hugeChars) {
        byte[] raw = resource(path);
        if (!new String(raw, StandardCharsets.ISO_8859_1).matches("(?s).*(FIFO|HUGE).*") && !path.contains("utf16")) return raw;
        String text = new String(raw, StandardCharsets.UTF_8).replace("file://FIFO", fifo.toUri().toString());
        if (text.contains("HUGE")) text = text.replace("HUGE", "9".repeat(hugeChars));
        if (path.contains("utf16")) {
            byte[] body = text.replace("encoding=\"UTF-8\"", "encoding=\"UTF-16\"").getBytes(StandardCharsets.UTF_16LE);
            byte[] out = new byte[body.length + 2];
            out[0] = (byte) 0xFF;
            out[1] = (byte) 0xFE;
            System.arraycopy(body, 0, out, 2, body.length);
            return out;
        }
        return text.getBytes(StandardCharsets.UTF_8);
    }

    /** A painting folder {@code dir/name} whose painting.xml is the prepared fixture. */
    static Path strokeFolder(Path dir, String name, String resource, Path fifo) {
        try {
            Path folder = Files.createDirectories(dir.resolve(name));
            Files.write(folder.resolve("painting.xml"), prepare(resource, fifo, HUGE_STROKE_CHARS));
            ImageFiles.writePng(new RgbaImage(8, 6), folder.resolve("painting.png"));
            ImageFiles.writePng(new RgbaImage(64, 64), folder.resolve("strokes-0.png"));
            ImageFiles.writePng(new RgbaImage(32, 16), folder.resolve("strokes-1.png"));
            Files.writeString(folder.resolve("garbage.png"), "this is text, not a PNG");
            Files.write(folder.resolve("huge.png"), resource("/hostile/map-header-100000x100000.png"));
            Path outside = Files.createDirectories(dir.resolve("outside-folder"));
            ImageFiles.writePng(new RgbaImage(64, 64), outside.resolve("strokes-0.png"));
            if (!Files.exists(dir.resolve("outside.png"))) ImageFiles.writePng(new RgbaImage(8, 6), dir.resolve("outside.png"));
            Files.createSymbolicLink(folder.resolve("link.png"), dir.resolve("outside.png"));
            Files.createSymbolicLink(folder.resolve("sub"), outside);
            return folder;
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /** A named pipe: opening it for reading blocks until someone writes, so a parser that follows an entity to it hangs. */
    static Path fifo(Path dir) {
        Path fifo = dir.resolve("secret.fifo");
        try {
            Process p = new ProcessBuilder("mkfifo", fifo.toString()).redirectErrorStream(true).start();
            if (p.waitFor() != 0) throw new IllegalStateException("mkfifo failed: " + new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8));
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IllegalStateException(e);
        }
        return fifo;
    }
}
