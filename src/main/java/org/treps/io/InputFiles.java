package org.treps.io;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import org.treps.model.BadInputException;
import org.treps.model.Painting;

/**
 * The files a command (or a GUI tab) reads, which no output may replace: the one definition every
 * place that chooses an output uses. A painting contributes what {@link Painting#files()} lists (its
 * folder, painting.xml, colour image and every atlas page, or a plain image's file); a command adds
 * its chain file, camera settings file and the maps it was given. A target is compared with each by
 * file identity ({@link Files#isSameFile}), so a symbolic or hard link to an input is caught too.
 */
public final class InputFiles {
    public static final InputFiles NONE = new InputFiles(List.of());

    private final List<Path> files;

    private InputFiles(List<Path> files) {
        this.files = Collections.unmodifiableList(files);
    }

    /** The given files; null entries (an option not given) are left out. */
    public static InputFiles of(Path... files) {
        return NONE.and(files);
    }

    /** Every file {@code painting} was read from; none for a painting made in memory. */
    public static InputFiles of(Painting painting) {
        return painting == null ? NONE : of(painting.files().toArray(new Path[0]));
    }

    /** These files and {@code more}; null entries are left out. */
    public InputFiles and(Path... more) {
        List<Path> all = new ArrayList<>(files);
        for (Path p : more) if (p != null) all.add(p);
        return new InputFiles(all);
    }

    public InputFiles and(InputFiles more) {
        return and(more.files.toArray(new Path[0]));
    }

    public List<Path> files() { return files; }

    /** For the writers' {@code Path... inputs} parameters, which come back here through {@link AtomicFiles}. */
    public Path[] toArray() { return files.toArray(new Path[0]); }

    /**
     * Throws when {@code target} is one of the inputs.
     *
     * @throws BadInputException naming the output and the input it would replace
     */
    public void refuse(Path target) {
        for (Path in : files)
            if (same(target, in))
                throw new BadInputException(target, "is the input " + in + "; refusing to overwrite an input file, choose another output name");
    }

    /** Whether {@code target} is {@code input}: the same path once normalised, or the same file on disk. */
    public static boolean same(Path target, Path input) {
        Path t = target.toAbsolutePath().normalize();
        Path i = input.toAbsolutePath().normalize();
        if (t.equals(i)) return true;
        if (!Files.exists(t) || !Files.exists(i)) return false;   // a file not yet there cannot be an input
        try {
            return Files.isSameFile(t, i);
        } catch (IOException e) {
            // both exist but cannot be compared (permissions): refuse rather than risk the input
            return true;
        }
    }

    @Override public String toString() { return "InputFiles" + files; }
}
