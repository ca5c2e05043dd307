package org.treps.io.capture;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.InvalidPathException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.treps.io.AtomicFiles;
import org.treps.model.BadInputException;

/**
 * The light-position file RTIBuilder and Relight write: the photo count on the first line, then one line a photo,
 * {@code FILE lx ly lz}, a direction towards the light in the camera frame (x to the image's right, y to its top,
 * z towards the camera). FILE is relative to the LP file's folder and may hold spaces (the last three fields are
 * the numbers); an absolute path from the machine that wrote the file (RTIBuilder writes those) that is not
 * there is looked for by its file name beside the LP file.
 */
public final class LpFile {
    /** One photo and the direction towards its light, not normalised. */
    public record Entry(Path photo, double x, double y, double z) {
        public double[] direction() { return new double[] {x, y, z}; }
    }

    private LpFile() {}

    /**
     * @throws BadInputException naming the file and line: a count that disagrees with the lines, a line that is
     *                           not FILE x y z, a light of zero length, a photo that is not there
     */
    public static List<Entry> read(Path lp) {
        if (!Files.isRegularFile(lp)) throw new BadInputException(lp, Files.exists(lp) ? "is not a file" : "light file not found");
        List<String> lines;
        try {
            lines = Files.readAllLines(lp, StandardCharsets.UTF_8);
        } catch (IOException e) {
            throw new BadInputException(lp, "cannot read (" + e.getMessage() + ")", e);
        }
        int first = 0;
        while (first < lines.size() && lines.get(first).isBlank()) first++;
        if (first == lines.size()) throw new BadInputException(lp, "is empty; an LP file starts with the photo count");
        int count;
        try {
            count = Integer.parseInt(lines.get(first).strip().replace("\uFEFF", ""));
        } catch (NumberFormatException e) {
            throw new BadInputException(lp, first + 1, "the first line must be the photo count, was \"" + lines.get(first).strip() + "\"");
        }
        if (count < 0) throw new BadInputException(lp, first + 1, "photo count " + count + " is negative");
        Path folder = lp.toAbsolutePath().getParent();
        List<Entry> out = new ArrayList<>();
        for (int i = first + 1; i < lines.size(); i++) {
            String line = lines.get(i).strip();
            if (line.isEmpty()) continue;
            out.add(parse(lp, i + 1, line, folder));
        }
        if (out.size() != count)
            throw new BadInputException(lp, first + 1, "says " + count + " photos but " + out.size() + (out.size() == 1 ? " line follows" : " lines follow"));
        return out;
    }

    /** The name (which may hold spaces), then three numbers. */
    private static final java.util.regex.Pattern LINE = java.util.regex.Pattern.compile("(.+?)\\s+(\\S+)\\s+(\\S+)\\s+(\\S+)");

    private static Entry parse(Path lp, int lineNo, String line, Path folder) {
        java.util.regex.Matcher m = LINE.matcher(line);
        if (!m.matches()) throw new BadInputException(lp, lineNo, "expected FILE lx ly lz, was \"" + line + "\"");
        double[] v = new double[3];
        for (int c = 0; c < 3; c++) {
            String s = m.group(2 + c);
            try {
                v[c] = Double.parseDouble(s);
            } catch (NumberFormatException e) {
                throw new BadInputException(lp, lineNo, "light direction \"" + s + "\" is not a number");
            }
            if (!Double.isFinite(v[c])) throw new BadInputException(lp, lineNo, "light direction " + s + " is not finite");
        }
        if (v[0] * v[0] + v[1] * v[1] + v[2] * v[2] < 1e-12)
            throw new BadInputException(lp, lineNo, "the light direction " + m.group(2) + " " + m.group(3) + " " + m.group(4) + " has no length");
        return new Entry(resolve(lp, lineNo, m.group(1).strip(), folder), v[0], v[1], v[2]);
    }

    private static Path resolve(Path lp, int lineNo, String name, Path folder) {
        Path given;
        try {
            given = folder.resolve(name.replace('\\', '/'));
        } catch (InvalidPathException e) {
            throw new BadInputException(lp, lineNo, "photo name \"" + name + "\" is not a valid path");
        }
        if (Files.isRegularFile(given)) return given.normalize();
        String base = name.replace('\\', '/');
        base = base.substring(base.lastIndexOf('/') + 1);
        Path beside = folder.resolve(base);
        if (!base.isEmpty() && Files.isRegularFile(beside)) return beside.normalize();
        throw new BadInputException(lp, lineNo, "photo " + name + " not found (looked for " + given.normalize() + ")");
    }

    /** Writes {@code entries} with each photo named relative to the LP file's folder where it can be; atomically. */
    public static void write(Path lp, List<Entry> entries, Path... inputs) {
        Path folder = lp.toAbsolutePath().normalize().getParent();
        StringBuilder sb = new StringBuilder().append(entries.size()).append('\n');
        for (Entry e : entries) {
            Path photo = e.photo().toAbsolutePath().normalize();
            String name = photo.startsWith(folder) ? folder.relativize(photo).toString().replace('\\', '/') : photo.toString();
            sb.append(name).append(String.format(Locale.ROOT, " %.6f %.6f %.6f%n", e.x(), e.y(), e.z()));
        }
        AtomicFiles.write(lp, temp -> Files.writeString(temp, sb, StandardCharsets.UTF_8), inputs);
    }
}
