package org.treps.io;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.InvalidPathException;
import java.nio.file.Path;

/**
 * Resolves file names found inside an input file against its folder, refusing any name that could
 * reach outside: absolute paths, {@code ..} segments, backslashes or drive letters (Windows-style
 * escapes), and symbolic links whose target lies outside the folder.
 */
public final class FolderPaths {
    private FolderPaths() {}

    /**
     * The file {@code name} inside {@code folder}.
     *
     * @return the resolved path, or throws with the reason the name was refused
     * @throws UnsafeNameException when the name escapes the folder
     */
    public static Path resolveInside(Path folder, String name) {
        if (name == null || name.isBlank()) throw new UnsafeNameException("the file name is empty");
        if (name.indexOf('\0') >= 0) throw new UnsafeNameException("file name '" + printable(name) + "' contains a NUL character");
        if (name.startsWith("/") || name.indexOf('\\') >= 0 || (name.length() > 1 && name.charAt(1) == ':'))
            throw new UnsafeNameException("file name '" + printable(name) + "' is absolute or uses backslashes; only names inside the painting folder are allowed");
        Path relative;
        try {
            relative = Path.of(name);
        } catch (InvalidPathException e) {
            throw new UnsafeNameException("file name '" + printable(name) + "' is not a valid path");
        }
        if (relative.isAbsolute()) throw new UnsafeNameException("file name '" + printable(name) + "' is absolute; only names inside the painting folder are allowed");
        for (Path part : relative)
            if (part.toString().equals(".."))
                throw new UnsafeNameException("file name '" + printable(name) + "' climbs out of the painting folder with '..'");
        Path resolved = folder.resolve(relative).normalize();
        if (Files.exists(resolved)) {
            try {
                Path realFolder = folder.toRealPath();
                Path real = resolved.toRealPath();
                if (!real.startsWith(realFolder))
                    throw new UnsafeNameException("file name '" + printable(name) + "' is a link to " + real + ", outside the painting folder");
            } catch (IOException e) {
                throw new UnsafeNameException("file name '" + printable(name) + "' cannot be resolved (" + e.getMessage() + ")");
            }
        }
        return resolved;
    }

    private static String printable(String name) {
        String s = name.length() > 80 ? name.substring(0, 80) + "..." : name;
        return s.replaceAll("\\p{Cntrl}", "?");
    }

    /** A name refused by {@link #resolveInside}; callers add the file and line. */
    public static final class UnsafeNameException extends RuntimeException {
        private static final long serialVersionUID = 1L;

        UnsafeNameException(String problem) {
            super(problem);
        }
    }
}
