package org.treps.io;

import java.lang.management.ManagementFactory;
import java.lang.management.MemoryPoolMXBean;
import java.lang.management.MemoryType;
import java.nio.file.Path;
import java.util.Arrays;
import org.treps.model.Painting;
import org.treps.model.SmoothStroke;
import org.treps.model.Stroke;
import org.treps.model.StrokeCursor;

/**
 * Run in a child JVM with a capped heap by {@link LargeStrokeFileTest}: reads a painting end to end
 * and prints, one per line, "count N", "smooth N", "image INDEX HASH" for every SAMPLE-th stroke,
 * "points TOTAL", and the peak heap used.
 */
public final class BoundedHeapRead {
    private BoundedHeapRead() {}

    public static void main(String[] args) {
        Path folder = Path.of(args[0]);
        int sample = Integer.parseInt(args[1]);
        long start = System.nanoTime();
        Painting p = PaintingFiles.open(folder);
        long scanned = System.nanoTime();
        StringBuilder out = new StringBuilder();
        out.append("declared ").append(p.strokeCount()).append('\n');
        int count = 0;
        int smooth = 0;
        long points = 0;
        try (StrokeCursor c = p.strokes()) {
            while (c.hasNext()) {
                Stroke s = c.next();
                if (s.index() != count) throw new IllegalStateException("stroke " + s.id() + " has index " + s.index() + ", expected " + count);
                if (s instanceof SmoothStroke ss) {
                    smooth++;
                    points += ss.points().size();
                }
                // every stroke's image is read, as a height builder would; only the sample is reported
                int hash = Arrays.hashCode(s.image().pixels());
                if (count % sample == 0) out.append("image ").append(count).append(' ').append(hash).append('\n');
                count++;
            }
        }
        out.append("scanMs ").append((scanned - start) / 1_000_000).append('\n');
        out.append("totalMs ").append((System.nanoTime() - start) / 1_000_000).append('\n');
        out.append("count ").append(count).append('\n');
        out.append("smooth ").append(smooth).append('\n');
        out.append("points ").append(points).append('\n');
        long peak = 0;
        for (MemoryPoolMXBean pool : ManagementFactory.getMemoryPoolMXBeans())
            if (pool.getType() == MemoryType.HEAP) peak += pool.getPeakUsage().getUsed();
        out.append("peakHeap ").append(peak).append('\n');
        out.append("maxHeap ").append(Runtime.getRuntime().maxMemory()).append('\n');
        System.out.print(out);
    }
}
