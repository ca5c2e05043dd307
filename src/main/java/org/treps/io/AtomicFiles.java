package org.treps.io;

import java.io.IOException;
import java.nio.channels.FileChannel;
import java.nio.file.AtomicMoveNotSupportedException;
import java.nio.file.FileAlreadyExistsException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.nio.file.StandardOpenOption;
import java.util.concurrent.ThreadLocalRandom;
import org.treps.model.BadInputException;

/**
 * Writes a file so that the target path only ever holds a complete file: the content goes to a temp
 * file in the same folder, which is then moved over the target in one step. A crash mid-write leaves
 * the previous file intact and no partial file under the final name; the content is forced to disk before the move
 * and the folder after it, so a power cut cannot either. A set of files that belongs together goes through
 * {@link AtomicFolders} instead.
 */
public final class AtomicFiles {
    @FunctionalInterface
    public interface Writer {
        void writeTo(Path temp) throws IOException;
    }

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
            moveInPlace(temp, abs);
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
     * Moves a complete temp file over {@code target} in one step, durably: the file's content is forced to disk
     * before the rename (else a power cut just after it can leave an empty file under the name, the old one gone),
     * and the folder after it (so the rename itself survives).
     */
    public static void moveInPlace(Path temp, Path target) throws IOException {
        force(temp);
        try {
            Files.move(temp, target, StandardCopyOption.ATOMIC_MOVE, StandardCopyOption.REPLACE_EXISTING);
        } catch (AtomicMoveNotSupportedException e) {
            Files.move(temp, target, StandardCopyOption.REPLACE_EXISTING);
        }
        forceFolder(target.toAbsolutePath().getParent());
    }

    /** fsync of one regular file's content and size. */
    public static void force(Path file) throws IOException {
        // opened for writing: some systems (Windows) flush only a handle that may write; a read-only file (one a
        // folder swap carries over) is flushed through a read handle, which is enough where it may not be written
        try (FileChannel ch = FileChannel.open(file, StandardOpenOption.WRITE)) {
            ch.force(true);
        } catch (java.nio.file.AccessDeniedException readOnly) {
            try (FileChannel ch = FileChannel.open(file, StandardOpenOption.READ)) {
                ch.force(true);
            }
        }
    }

    /**
     * fsync of a folder, which makes the names created, renamed or removed in it durable. Where folders cannot be
     * opened (Windows) the system keeps its own metadata journal, so that failure is not one.
     */
    public static void forceFolder(Path dir) {
        try (FileChannel ch = FileChannel.open(dir, StandardOpenOption.READ)) {
            ch.force(true);
        } catch (IOException | UnsupportedOperationException e) {
            // see above: nothing more can be done from Java on such a system
        }
    }

    /**
     * An empty file {@code .NAME.RANDOM.part} in {@code dir}, made with the user's usual permissions
     * (Files.createTempFile would make it owner-only, and the move would keep that).
     */
    public static Path newTempFile(Path dir, String name) throws IOException {
        for (int attempt = 0; ; attempt++) {
            // a plain random number: the name need only be new, which createFile checks (it refuses an existing name, a link
            // included); a SecureRandom's providers cost a short command 10-20 ms of CPU to start (docs/performance.md, "Meshes against a native peer")
            Path candidate = dir.resolve("." + name + "." + Long.toHexString(ThreadLocalRandom.current().nextLong() & Long.MAX_VALUE) + ".part");
            try {
                return Files.createFile(candidate);
            } catch (FileAlreadyExistsException e) {
                if (attempt > 100) throw e;
            }
        }
    }
}
