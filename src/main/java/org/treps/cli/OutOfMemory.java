package org.treps.cli;

import java.lang.management.ManagementFactory;
import java.util.HashSet;
import java.util.Locale;
import java.util.Set;

/**
 * The one line an {@link OutOfMemoryError} becomes (docs/cli.md, exit code 4): which command ran out, where in
 * TRePS, the heap it had ({@link Runtime#maxMemory}) and the setting that gives it more. A stack trace tells a
 * user nothing they can act on; the heap size and the variable to raise it do.
 */
final class OutOfMemory {
    /** The launcher's variable for the heap (./treps); the user's value wins over the launcher's choice. */
    static final String HEAP_VARIABLE = "TREPS_HEAP";
    private static final long MB = 1024L * 1024;

    private OutOfMemory() {}

    /** The OutOfMemoryError that {@code t} is or was caused by (a worker's error arrives wrapped); null when none. */
    static OutOfMemoryError find(Throwable t) {
        Set<Throwable> seen = new HashSet<>();
        for (Throwable c = t; c != null && seen.add(c); c = c.getCause())
            if (c instanceof OutOfMemoryError e) return e;
        return null;
    }

    /** The line for {@code e} thrown while {@code command} ran, with this JVM's heap and the machine's memory. */
    static String line(String command, OutOfMemoryError e) {
        return line(command, e, Runtime.getRuntime().maxMemory(), physicalMemory());
    }

    /**
     * @param maxHeap  the heap the JVM had, bytes
     * @param physical the machine's memory, bytes; 0 when unknown
     */
    static String line(String command, OutOfMemoryError e, long maxHeap, long physical) {
        String where = where(e);
        String what = "treps: out of memory: " + command + (where == null ? "" : " (in " + where + ")");
        String message = e.getMessage() == null ? "" : e.getMessage();
        if (message.startsWith("Requested array size")) {
            // a single array beyond Java's limit: no heap is large enough, so do not send the user to -Xmx
            return what + " asked for one array larger than Java allows (" + message + "); the image is too large for TRePS";
        }
        String had = " ran out of its " + size(maxHeap) + " Java heap"
                + (message.isEmpty() || message.equals("Java heap space") ? "" : " (" + message + ")");
        if (physical > 0 && maxHeap >= physical * 3 / 4) {
            return what + had + ", already 3/4 of this machine's " + size(physical)
                    + "; build it on a machine with more memory, or with fewer --threads";
        }
        String more = xmx(suggestion(maxHeap, physical));
        return what + had + "; give it more: " + HEAP_VARIABLE + "=" + more + " ./treps " + command
                + " ..., or JAVA_TOOL_OPTIONS=-Xmx" + more + " for java -jar";
    }

    /** Twice the heap, rounded up to a power of two in MB, but no more than 3/4 of the machine's memory. */
    static long suggestion(long maxHeap, long physical) {
        long mb = Math.max(64, Long.highestOneBit(Math.max(1, 2 * maxHeap / MB - 1)) << 1);
        long bytes = mb * MB;
        if (physical > 0) bytes = Math.min(bytes, physical * 3 / 4 / MB * MB);
        return bytes;
    }

    /** {@code bytes} as an -Xmx value: whole gigabytes as "2g", anything else in megabytes. */
    static String xmx(long bytes) {
        long mb = bytes / MB;
        return mb % 1024 == 0 ? mb / 1024 + "g" : mb + "m";
    }

    private static String size(long bytes) {
        long mb = Math.round(bytes / (double) MB);
        return mb < 1024 ? mb + " MB" : String.format(Locale.ROOT, "%.1f GB", bytes / (double) (1024 * MB));
    }

    /** The innermost TRePS frame outside the CLI, as package-in-treps.Class.method: what the command was doing. */
    private static String where(Throwable e) {
        for (StackTraceElement f : e.getStackTrace()) {
            String c = f.getClassName();
            if (c.startsWith("org.treps.") && !c.startsWith("org.treps.cli.")) {
                String shortName = c.substring("org.treps.".length());
                int inner = shortName.indexOf('$');
                return (inner < 0 ? shortName : shortName.substring(0, inner)) + "." + f.getMethodName();
            }
        }
        return null;
    }

    private static long physicalMemory() {
        try {
            if (ManagementFactory.getOperatingSystemMXBean() instanceof com.sun.management.OperatingSystemMXBean os)
                return os.getTotalMemorySize();
        } catch (RuntimeException | LinkageError e) {
            // a JVM without the com.sun.management bean: no cap on the advice
        }
        return 0;
    }
}
