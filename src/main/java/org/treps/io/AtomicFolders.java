package org.treps.io;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.AtomicMoveNotSupportedException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.security.SecureRandom;
import java.util.Comparator;
import java.util.List;
import java.util.function.Predicate;
import java.util.stream.Stream;
import org.treps.model.BadInputException;

/**
 * Writes a set of files that only make sense together (a Relight export's info.json and planes, a stroke painting's
 * painting.xml and atlas pages) as one folder that is swapped in whole: the new set is written into a hidden sibling
 * {@code .NAME.RANDOM.part}, forced to disk, and renamed over the old folder, which is first renamed aside and only
 * deleted once the new one is in place. A reader, or a crash, finds the old set or the new one, never a mix, and
 * never planes an earlier, larger set left behind; other files in the folder are kept. Between the two renames (microseconds) the set sits under
 * {@code .NAME.RANDOM.old}; the next write to the folder puts it back first.
 */
public final class AtomicFolders {
    @FunctionalInterface
    public interface Writer {
        /** Writes the whole set into {@code folder}, a new empty folder. */
        void writeTo(Path folder) throws IOException;
    }

    /**
     * What the folder holds, so that the swap never deletes a file that is not part of the set.
     *
     * @param what    the set's name in messages ("Relight export")
     * @param belongs whether a file name is one an earlier set of this kind writes
     */
    public record Kind(String what, Predicate<String> belongs) {}

    private static final SecureRandom RANDOM = new SecureRandom();
    private static final String PART = ".part", OLD = ".old";

    private AtomicFolders() {}

    /**
     * Makes {@code target} hold exactly what {@code writer} writes, and the plain files it held that are not part of a
     * set of {@code kind} (carried over unchanged). Refused: a folder with subfolders or links (not carried), a folder
     * that is one of {@code inputs} or holds one under a name of the set, and the working folder.
     *
     * @throws BadInputException naming the folder and what is wrong, with nothing changed
     */
    public static void write(Path target, Kind kind, Writer writer, Path... inputs) {
        Path abs = resolved(target);
        Path parent = abs.getParent();
        if (parent == null) throw new BadInputException(target, "is a file system root; write the " + kind.what() + " into a folder below it");
        String name = abs.getFileName().toString();
        restoreAside(parent, name);
        refuseUnsafe(target, abs, kind, inputs);
        Path temp = null;
        try {
            Files.createDirectories(parent);
            temp = newSibling(parent, name, PART);
            writer.writeTo(temp);
            carryOver(abs, temp, kind);
            forceAll(temp);
            swapIn(temp, abs);
            temp = null;
        } catch (IOException | UncheckedIOException e) {
            throw new BadInputException(target, "cannot write the " + kind.what() + " (" + e.getMessage() + ")", e);
        } finally {
            if (temp != null) deleteTree(temp);
        }
    }

    /** The folder through any link to it: the swap renames the real folder, not the link that names it. */
    private static Path resolved(Path target) {
        Path abs = target.toAbsolutePath().normalize();
        if (!Files.isDirectory(abs)) return abs;
        try {
            return abs.toRealPath();
        } catch (IOException e) {
            throw new BadInputException(target, "cannot resolve the folder (" + e.getMessage() + ")", e);
        }
    }

    private static void refuseUnsafe(Path target, Path abs, Kind kind, Path... inputs) {
        InputFiles.of(inputs).refuse(target);
        if (Files.exists(abs) && !Files.isDirectory(abs)) throw new BadInputException(target, "is a file; the " + kind.what() + " needs a folder");
        if (!Files.isDirectory(abs)) return;
        // the swap would leave this process, and the shell that started it, in a deleted folder
        if (Path.of("").toAbsolutePath().normalize().startsWith(abs))
            throw new BadInputException(target, "is the working folder (or holds it), and the " + kind.what() + " replaces the folder; name a folder inside it");
        for (Path in : inputs) {
            if (in != null && inside(in, abs) && kind.belongs().test(in.getFileName().toString()))
                throw new BadInputException(target, "holds the input " + in + ", which the " + kind.what() + " would replace; choose another folder");
        }
        for (Path e : entries(target, abs)) {
            if (!Files.isRegularFile(e, java.nio.file.LinkOption.NOFOLLOW_LINKS) && !kind.belongs().test(leftoverOf(e.getFileName().toString())))
                throw new BadInputException(target, "holds " + e.getFileName() + ", which is not a plain file; the " + kind.what()
                        + " replaces the folder and keeps only the plain files beside it, so choose a folder without subfolders or links");
        }
    }

    private static List<Path> entries(Path target, Path folder) {
        try (Stream<Path> entries = Files.list(folder)) {
            return entries.toList();
        } catch (IOException e) {
            throw new BadInputException(target, "cannot list the folder (" + e.getMessage() + ")", e);
        }
    }

    /**
     * The files beside an earlier set that are not part of it (a user's notes, another export) go into the new folder
     * too, as hard links where the file system has them (the same file, instantly), else as copies: until the swap
     * the old folder still holds them, after it the new one does.
     */
    private static void carryOver(Path old, Path temp, Kind kind) throws IOException {
        if (!Files.isDirectory(old)) return;
        for (Path e : entries(old, old)) {
            String n = e.getFileName().toString();
            if (kind.belongs().test(leftoverOf(n))) continue;   // the new set replaces it, or it is a temp file of ours
            Path to = temp.resolve(n);
            if (Files.exists(to, java.nio.file.LinkOption.NOFOLLOW_LINKS))
                throw new IOException("the new " + kind.what() + " wrote " + n + ", which the folder already holds as a file of its own");
            try {
                Files.createLink(to, e);
            } catch (UnsupportedOperationException | IOException noLinks) {
                Files.copy(e, to, StandardCopyOption.COPY_ATTRIBUTES);
            }
        }
    }

    /** The name a temp file of {@link AtomicFiles} ({@code .NAME.RANDOM.part}, left by a crash) stands for; else {@code name}. */
    private static String leftoverOf(String name) {
        java.util.regex.Matcher m = LEFTOVER.matcher(name);
        return m.matches() ? m.group(1) : name;
    }

    private static final java.util.regex.Pattern LEFTOVER = java.util.regex.Pattern.compile("\\.(.+)\\.[0-9a-f]+\\.part");

    /** Whether {@code file} lies in {@code folder} (through links too, when it exists). */
    private static boolean inside(Path file, Path folder) {
        Path f = file.toAbsolutePath().normalize();
        if (f.startsWith(folder)) return true;
        try {
            return Files.exists(f) && f.toRealPath().startsWith(folder);
        } catch (IOException e) {
            return true;   // cannot tell: keep the input rather than risk it
        }
    }

    /**
     * The two renames. The old folder stays whole under its aside name until the new one holds the target name;
     * if that second rename fails the old one is put back.
     */
    private static void swapIn(Path temp, Path target) throws IOException {
        Path parent = target.getParent();
        if (!Files.exists(target, java.nio.file.LinkOption.NOFOLLOW_LINKS)) {
            rename(temp, target);
            AtomicFiles.forceFolder(parent);
            return;
        }
        Path aside = newSibling(parent, target.getFileName().toString(), OLD);
        Files.delete(aside);   // reserved a free name; rename needs it absent
        rename(target, aside);
        try {
            rename(temp, target);
        } catch (IOException e) {
            rename(aside, target);
            throw e;
        }
        AtomicFiles.forceFolder(parent);
        deleteTree(aside);
    }

    private static void rename(Path from, Path to) throws IOException {
        try {
            Files.move(from, to, StandardCopyOption.ATOMIC_MOVE);
        } catch (AtomicMoveNotSupportedException e) {
            throw new IOException("the file system cannot rename " + from + " to " + to + " in one step", e);
        }
    }

    /** A crash between the two renames left the last complete set aside and no folder under its name: put it back. */
    private static void restoreAside(Path parent, String name) {
        Path target = parent.resolve(name);
        if (Files.exists(target, java.nio.file.LinkOption.NOFOLLOW_LINKS) || !Files.isDirectory(parent)) return;
        try (Stream<Path> siblings = Files.list(parent)) {
            List<Path> aside = siblings.filter(p -> isSibling(p, name, OLD) && Files.isDirectory(p)).toList();
            if (aside.size() == 1) rename(aside.get(0), target);   // with several, which is the last is unknown: leave them
        } catch (IOException e) {
            throw new BadInputException(target, "cannot restore the earlier folder set aside beside it (" + e.getMessage() + ")", e);
        }
    }

    private static boolean isSibling(Path p, String name, String suffix) {
        String n = p.getFileName().toString();
        return n.startsWith("." + name + ".") && n.endsWith(suffix) && n.length() > name.length() + 2 + suffix.length();
    }

    /** A new empty folder {@code .NAME.RANDOM.SUFFIX} in {@code parent}. */
    private static Path newSibling(Path parent, String name, String suffix) throws IOException {
        for (int attempt = 0; ; attempt++) {
            Path candidate = parent.resolve("." + name + "." + Long.toHexString(RANDOM.nextLong() & Long.MAX_VALUE) + suffix);
            try {
                return Files.createDirectory(candidate);
            } catch (java.nio.file.FileAlreadyExistsException e) {
                if (attempt > 100) throw e;
            }
        }
    }

    /** Every file of the new set, then its folder, on disk before the rename makes it the set. */
    private static void forceAll(Path folder) throws IOException {
        try (Stream<Path> files = Files.walk(folder)) {
            for (Path f : files.filter(Files::isRegularFile).toList()) AtomicFiles.force(f);
        }
        AtomicFiles.forceFolder(folder);
    }

    private static void deleteTree(Path folder) {
        try (Stream<Path> files = Files.walk(folder)) {
            for (Path f : files.sorted(Comparator.reverseOrder()).toList()) Files.deleteIfExists(f);
        } catch (IOException | UncheckedIOException e) {
            // a hidden leftover folder is harmless: the set under the target name is complete
        }
    }
}
