package org.treps.robustness;

import com.sun.management.GarbageCollectionNotificationInfo;
import java.lang.management.GarbageCollectorMXBean;
import java.lang.management.ManagementFactory;
import java.lang.management.MemoryUsage;
import java.util.concurrent.atomic.AtomicLong;
import javax.management.NotificationEmitter;
import javax.management.openmbean.CompositeData;
import org.treps.cli.Main;

/**
 * A {@code treps} command line run in this JVM ({@link Main#run}), then "key value" lines: "exit CODE"; "liveHeap
 * BYTES", the most heap still in use after any garbage collection (what the command held at once, near enough);
 * "peakHeap BYTES", the sum of the heap pools' peaks (an upper bound, swollen by garbage the collector had not yet
 * needed to clear); "maxHeap BYTES". For a child JVM with a capped heap that measures what a real command needed.
 */
public final class BuildChild {
    private BuildChild() {}

    public static void main(String[] args) {
        AtomicLong live = new AtomicLong();
        for (GarbageCollectorMXBean gc : ManagementFactory.getGarbageCollectorMXBeans()) {
            ((NotificationEmitter) gc).addNotificationListener((n, handback) -> {
                if (!n.getType().equals(GarbageCollectionNotificationInfo.GARBAGE_COLLECTION_NOTIFICATION)) return;
                var info = GarbageCollectionNotificationInfo.from((CompositeData) n.getUserData()).getGcInfo();
                long used = 0;
                // the after-GC usage of every pool the collector reports, heap pools only (no metaspace, code cache)
                for (var pool : ManagementFactory.getMemoryPoolMXBeans())
                    if (pool.getType() == java.lang.management.MemoryType.HEAP) {
                        MemoryUsage u = info.getMemoryUsageAfterGc().get(pool.getName());
                        if (u != null) used += u.getUsed();
                    }
                live.accumulateAndGet(used, Math::max);
            }, null, null);
        }
        int code = Main.run(args);
        System.out.println("exit " + code);
        System.out.println("liveHeap " + live.get());
        System.out.println("peakHeap " + StressChild.peakHeap());
        System.out.println("maxHeap " + Runtime.getRuntime().maxMemory());
    }
}
