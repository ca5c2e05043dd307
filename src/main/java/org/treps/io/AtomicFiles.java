package org.treps.io;

import java.io.IOException;
import java.nio.file.AtomicMoveNotSupportedException;
import java.nio.file.FileAlreadyExistsException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.security.SecureRandom;
import org.treps.model.BadInputException;

/**
 * Writes a file so that the target path only ever holds a complete file: the content goes to a temp
 * file in the same folder, which is then moved over the target in one step. A crash mid-write leaves
 * the previous file intact and no partial file under the final name.
 */
public final class AtomicFiles {
    @FunctionalInterface
    public interface Writer {
        void writeTo(Path temp) throws IOException;
    }

    private static final SecureRandom RANDOM = new SecureRandom();

    private AtomicFiles() {}

    /** Writes {@code target} through {@code writer}; refuses when {@code target} is one of {@code inputs} ({@link InputFiles}). */
    public static void write(Path target, Writer writer, Path... inputs) {
        Path abs = target.toAbsolutePath().normalize();
        InputFiles.of(inputs).refuse(target);
        Path dir = abs.getParent();
        try {
            Files.createDirectories(dir);
        } catch (IOException e) {
            throw new BadInputException(target, "cannot create the folder " + dir + " (" + e.getMessage() + ")", e);
        }
        Path temp = null;
        try {
            temp = newTempFile(dir, abs.getFileName().toString());
            writer.writeTo(temp);
            try {
                Files.move(temp, abs, StandardCopyOption.ATOMIC_MOVE, StandardCopyOption.REPLACE_EXISTING);
            } catch (AtomicMoveNotSupportedException e) {
                Files.move(temp, abs, StandardCopyOption.REPLACE_EXISTING);
            }
            temp = null;
        } catch (IOException e) {
            throw new BadInputException(target, "cannot write (" + e.getMessage() + ")", e);
        } finally {
            if (temp != null) {
                try {
                    Files.deleteIfExists(temp);
                } catch (IOException ignored) {
                    // the temp file has a dot name and a .part suffix; leaving it is harmless
                }
            }
        }
    }

    /**
     * An empty file {@code .NAME.RANDOM.part} in {@code dir}, made with the user's usual permissions
     * (Files.createTempFile would make it owner-only, and the move would keep that).
     */
    public static Path newTempFile(Path dir, String name) throws IOException {
        for (int attempt = 0; ; attempt++) {
            Path candidate = dir.resolve("." + name + "." + Long.toHexString(RANDOM.nextLong() & Long.MAX_VALUE) + ".part");
            try {
                return Files.createFile(candidate);
            } catch (FileAlreadyExistsException e) {
                if (attempt > 100) throw e;
            }
        }
    }
}
