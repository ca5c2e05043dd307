package org.treps.io;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Random;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.treps.model.ControlPoint;
import org.treps.model.RgbaImage;
import org.treps.model.SimpleStroke;
import org.treps.model.SmoothStroke;
import org.treps.model.Stroke;
import org.treps.model.Stroke.Placement;
import org.treps.model.StrokeImageSource;

/**
 * A generated painting of 100,000 strokes (1,000,000 with -Pheavy) read end to end by a child JVM
 * whose heap is capped at 256 MB: the reader must stream, never hold the strokes.
 */
class LargeStrokeFileTest {
    private static final int PAGES = 6;
    private static final int PAGE_SIDE = 512;
    private static final int SAMPLE = 997;

    @TempDir Path dir;

    @Test void hundredThousandStrokesReadInA256MbHeap() throws Exception {
        readInChildJvm(100_000);
    }

    @Test void millionStrokesReadInA256MbHeap() throws Exception {
        org.junit.jupiter.api.Assumptions.assumeTrue(Boolean.getBoolean("treps.test.heavy"), "heavy stress variant (-Pheavy)");
        readInChildJvm(1_000_000);
    }

    private void readInChildJvm(int count) throws Exception {
        Path folder = dir.resolve("big");
        Expected expected = write(folder, count);

        List<String> lines = runChild(folder);
        Files.write(Path.of("target", "large-stroke-file-" + count + ".txt"), lines);

        Map<String, String> values = new HashMap<>();
        List<String> images = new ArrayList<>();
        for (String l : lines) {
            if (l.startsWith("image ")) images.add(l);
            else values.put(l.substring(0, l.indexOf(' ')), l.substring(l.indexOf(' ') + 1));
        }
        assertThat(values.get("declared")).isEqualTo(Integer.toString(count));
        assertThat(values.get("count")).isEqualTo(Integer.toString(count));
        assertThat(values.get("smooth")).isEqualTo(Integer.toString(expected.smooth));
        assertThat(values.get("points")).isEqualTo(Long.toString(expected.points));
        assertThat(images).containsExactlyElementsOf(expected.images);
        assertThat(Long.parseLong(values.get("maxHeap"))).isLessThanOrEqualTo(256L << 20);
    }

    private static final class Expected {
        int smooth;
        long points;
        final List<String> images = new ArrayList<>();
    }

    /** Streams the strokes to the writer; pages are used in runs with some hopping back, as a painter would. */
    private static Expected write(Path folder, int count) {
        Random rnd = new Random(20101);
        List<RgbaImage> pages = new ArrayList<>();
        for (int i = 0; i < PAGES; i++) pages.add(pattern(i));
        StrokeImageSource images = StrokeImageSource.inMemory(pages);
        Expected e = new Expected();
        try (StrokeFileWriter w = StrokeFileWriter.create(folder, 1024, 768)) {
            w.colourImage(new RgbaImage(1024, 768));
            for (int i = 0; i < PAGES; i++) w.atlasPage(i, pages.get(i));
            for (int i = 0; i < count; i++) {
                int page = rnd.nextInt(10) == 0 ? rnd.nextInt(PAGES) : (int) ((long) i * PAGES / count);
                int sw = 4 + rnd.nextInt(40);
                int sh = 4 + rnd.nextInt(30);
                Placement pl = new Placement(i, i, rnd.nextInt(1100) - 40, rnd.nextInt(800) - 16, sw, sh, page,
                        rnd.nextInt(PAGE_SIDE - sw), rnd.nextInt(PAGE_SIDE - sh), rnd.nextInt(4));
                Stroke s;
                if (rnd.nextInt(3) == 0) {
                    int n = 2 + rnd.nextInt(3);
                    List<ControlPoint> pts = new ArrayList<>(n);
                    for (int k = 0; k < n; k++) pts.add(new ControlPoint(rnd.nextInt(10240) / 10.0, rnd.nextInt(7680) / 10.0, rnd.nextInt(11) / 10.0));
                    s = new SmoothStroke(pl, images, rnd.nextInt(1 << 24), 2 + rnd.nextInt(30), pts);
                    e.smooth++;
                    e.points += n;
                } else {
                    s = new SimpleStroke(pl, images);
                }
                w.stroke(s);
                if (i % SAMPLE == 0) e.images.add("image " + i + " " + java.util.Arrays.hashCode(s.image().pixels()));
            }
        }
        return e;
    }

    /** A page every rectangle of which differs, yet compresses well (PNG's filters like gradients). */
    private static RgbaImage pattern(int page) {
        int[] px = new int[PAGE_SIDE * PAGE_SIDE];
        for (int y = 0; y < PAGE_SIDE; y++)
            for (int x = 0; x < PAGE_SIDE; x++)
                px[y * PAGE_SIDE + x] = ((x * 3 + page * 40) & 0xFF) << 24 | (x & 0xFF) << 16 | (y & 0xFF) << 8 | ((x ^ y) + page) & 0xFF;
        return new RgbaImage(PAGE_SIDE, PAGE_SIDE, px);
    }

    private static List<String> runChild(Path folder) throws IOException, InterruptedException {
        Path java = Path.of(System.getProperty("java.home"), "bin", "java");
        ProcessBuilder pb = new ProcessBuilder(java.toString(), "-Xmx256m", "-Djava.awt.headless=true",
                "-cp", System.getProperty("java.class.path"), BoundedHeapRead.class.getName(), folder.toString(), Integer.toString(SAMPLE));
        Path err = Files.createTempFile(folder.getParent(), "child", ".err");
        pb.redirectError(err.toFile());
        Process child = pb.start();
        byte[] out = child.getInputStream().readAllBytes();
        if (!child.waitFor(5, TimeUnit.MINUTES)) {
            child.destroyForcibly();
            throw new AssertionError("the child JVM did not finish in 5 minutes");
        }
        assertThat(child.exitValue()).as("child JVM exit code; stderr: %s", Files.readString(err)).isZero();
        return new String(out, StandardCharsets.UTF_8).lines().toList();
    }
}
