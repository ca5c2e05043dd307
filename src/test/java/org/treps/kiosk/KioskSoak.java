package org.treps.kiosk;

import static org.assertj.core.api.Assertions.assertThat;

import com.sun.tools.attach.VirtualMachine;
import java.io.IOException;
import java.lang.management.ManagementFactory;
import java.lang.management.MemoryMXBean;
import java.lang.management.ThreadMXBean;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.TimeUnit;
import java.util.stream.Stream;
import javax.management.MBeanServerConnection;
import javax.management.remote.JMXConnector;
import javax.management.remote.JMXConnectorFactory;
import javax.management.remote.JMXServiceURL;

/**
 * What every kiosk soak shares (KioskSoakTest: one camera; RigKioskSoakTest: a rig with room light): the run's
 * length, sampling a running kiosk from outside every 30 s (heap after a full GC through JMX, resident set size, OS
 * threads and open file descriptors from /proc, frame rate from its status file) with a disturbance once a minute,
 * the close with a wait for late crashes, and the trend fit and its thresholds (docs/performance.md, "Kiosk soak").
 */
final class KioskSoak {
    /** Heap after GC may rise at most this much per hour: 4 MB/h is 0.7 GB a week, caught; one event object per frame is 20 MB/h. */
    static final double HEAP_MB_PER_HOUR = 4;
    /** Native memory is noisier (malloc arenas, llvmpipe's caches); 20 MB/h still catches one leaked frame a second (280 MB/h). */
    static final double RSS_MB_PER_HOUR = 20;
    /** Threads and file descriptors must come back: at most this many above the first sample after the warm-up, ever. */
    static final int THREADS_ABOVE = 2, FILES_ABOVE = 4;
    /** The late frame rate may be this fraction of the early one: below it, the kiosk is slowing down. */
    static final double SLOWDOWN_ALLOWED = 0.8;
    /**
     * After the kiosk has exited, how long to go on looking for a crash report: a native crash in a thread still
     * ending (a camera's, GL's) can come seconds after the close request, later than an exit check right away sees.
     */
    static final double LATE_CRASH_SECONDS = 15;

    private KioskSoak() {}

    record Sample(double minutes, double heapMb, double rssMb, int threads, int javaThreads, int files, double fps, long frames) {}

    /** Something done to the kiosk once a minute (a camera taken away and given back); returns the log line to wait after next. */
    interface Disturbance {
        int apply(KioskProcess k, int afterLogLine) throws Exception;
    }

    /** The run's length in minutes: treps.soak.minutes (10 by default), at least an hour with -Pheavy. */
    static double minutes() {
        double minutes = Double.parseDouble(System.getProperty("treps.soak.minutes", "10"));
        return Boolean.getBoolean("treps.test.heavy") ? Math.max(minutes, 60) : minutes;
    }

    /** The first minutes that the fit leaves out (JIT, Java 3D's caches, malloc arenas). */
    static double warmUp(double minutes) { return Math.min(2, minutes / 4); }

    /** Samples the running kiosk {@code k} every treps.soak.sample.seconds (30) for {@code minutes}, disturbing it once a minute. */
    static List<Sample> sample(KioskProcess k, double minutes, int afterLogLine, Disturbance disturbance) throws Exception {
        double every = Double.parseDouble(System.getProperty("treps.soak.sample.seconds", "30"));
        List<Sample> samples = new ArrayList<>();
        VirtualMachine vm = VirtualMachine.attach(Long.toString(k.process.pid()));
        String address = vm.startLocalManagementAgent();
        try (JMXConnector jmx = JMXConnectorFactory.connect(new JMXServiceURL(address))) {
            MBeanServerConnection server = jmx.getMBeanServerConnection();
            MemoryMXBean memory = ManagementFactory.newPlatformMXBeanProxy(server, ManagementFactory.MEMORY_MXBEAN_NAME, MemoryMXBean.class);
            ThreadMXBean threads = ManagementFactory.newPlatformMXBeanProxy(server, ManagementFactory.THREAD_MXBEAN_NAME, ThreadMXBean.class);
            long start = System.nanoTime();
            int lines = afterLogLine;
            for (int i = 0; ; i++) {
                // the sampling schedule: one sample every `every` seconds of the run
                long wait = start + (long) (i * every * 1e9) - System.nanoTime();
                if (wait > 0) TimeUnit.NANOSECONDS.sleep(wait);
                double t = (System.nanoTime() - start) / 60e9;
                memory.gc();
                double heap = memory.getHeapMemoryUsage().getUsed() / 1048576.0;
                String status = k.awaitStatus(s -> true, 10);
                long pid = k.process.pid();
                samples.add(new Sample(t, heap, procStatus(pid, "VmRSS") / 1024.0, procStatus(pid, "Threads"), threads.getThreadCount(),
                        openFiles(pid), Double.parseDouble(KioskProcess.field(status, "fps")), Long.parseLong(KioskProcess.field(status, "frames"))));
                if (t >= minutes) break;
                if (i % 2 == 1) lines = disturbance.apply(k, lines);
            }
        } finally {
            vm.detach();
        }
        return samples;
    }

    /**
     * SIGTERM, as a service manager stops the kiosk: it must exit 0 within 20 s, and no crash report may appear in its
     * folder (where KioskProcess points HotSpot's) until {@link #LATE_CRASH_SECONDS} after it exited.
     *
     * @return the exit code and seconds from the request to the exit, for the record
     */
    static String closeAndWatchForLateCrash(KioskProcess k) throws IOException, InterruptedException {
        long asked = System.nanoTime();
        k.process.destroy();
        assertThat(k.process.waitFor(20, TimeUnit.SECONDS)).as("kiosk exited within 20 s of SIGTERM").isTrue();
        double exitedAfter = (System.nanoTime() - asked) / 1e9;
        // an exited process leaves nothing more to wait on: this is the wait itself, for a file a dying JVM writes
        long end = System.nanoTime() + (long) (LATE_CRASH_SECONDS * 1e9);
        while (System.nanoTime() < end) {
            assertThat(crashReports(k.dir)).as("crash reports after the close").isEmpty();
            Thread.sleep(500);
        }
        assertThat(crashReports(k.dir)).as("crash reports %.0f s after the close", LATE_CRASH_SECONDS).isEmpty();
        assertThat(k.process.exitValue()).as("exit code; output: %s", Files.readString(k.dir.resolve("kiosk-output.txt"))).isZero();
        return String.format(Locale.ROOT, "exit code %d, %.1f s after SIGTERM; no hs_err_pid*.log %.0f s later", k.process.exitValue(),
                exitedAfter, LATE_CRASH_SECONDS);
    }

    private static List<Path> crashReports(Path dir) throws IOException {
        try (Stream<Path> files = Files.walk(dir)) {
            return files.filter(p -> p.getFileName().toString().startsWith("hs_err_pid")).toList();
        }
    }

    private static int procStatus(long pid, String key) throws IOException {
        for (String line : Files.readAllLines(Path.of("/proc", Long.toString(pid), "status")))
            if (line.startsWith(key + ":")) return Integer.parseInt(line.replaceAll("[^0-9]", ""));
        throw new IllegalStateException(key + " not in /proc/" + pid + "/status");
    }

    private static int openFiles(long pid) throws IOException {
        try (Stream<Path> fds = Files.list(Path.of("/proc", Long.toString(pid), "fd"))) {
            return (int) fds.count();
        }
    }

    /**
     * The Theil-Sen line through the samples: the median of the slopes between every pair of samples, and the
     * median intercept for it. Resident memory has short spikes (a camera re-open's buffers, given back seconds
     * later); a leak raises the floor under them. The median ignores up to ~29% of outlying samples, where a
     * least-squares line is dragged up by a single spike near the end.
     */
    static double[] fit(double[] x, double[] y) {
        List<Double> slopes = new ArrayList<>();
        for (int i = 0; i < x.length; i++)
            for (int j = i + 1; j < x.length; j++)
                if (x[j] != x[i]) slopes.add((y[j] - y[i]) / (x[j] - x[i]));
        double slope = median(slopes);
        List<Double> intercepts = new ArrayList<>();
        for (int i = 0; i < x.length; i++) intercepts.add(y[i] - slope * x[i]);
        return new double[] {slope, median(intercepts)};
    }

    static double median(List<Double> v) {
        if (v.isEmpty()) return 0;
        List<Double> s = v.stream().sorted().toList();
        int n = s.size();
        return n % 2 == 1 ? s.get(n / 2) : (s.get(n / 2 - 1) + s.get(n / 2)) / 2;
    }

    /**
     * Writes {@code name}.csv, one {@code name}-SERIES.png per series and {@code name}-summary.txt (with {@code notes}
     * after the series' lines) under {@code out}, then asserts the thresholds on the samples after {@code warmUp}.
     */
    static void report(List<Sample> samples, double warmUp, Path out, String name, String notes) throws IOException {
        StringBuilder csv = new StringBuilder("minutes,heap_after_gc_mb,rss_mb,os_threads,java_threads,open_files,fps,frames\n");
        for (Sample s : samples)
            csv.append(String.format(Locale.ROOT, "%.2f,%.2f,%.1f,%d,%d,%d,%.1f,%d%n", s.minutes(), s.heapMb(), s.rssMb(), s.threads(),
                    s.javaThreads(), s.files(), s.fps(), s.frames()));
        Files.writeString(out.resolve(name + ".csv"), csv);
        int from = 0;
        while (from < samples.size() - 1 && samples.get(from).minutes() < warmUp) from++;
        List<Sample> settled = samples.subList(from, samples.size());
        double[] t = samples.stream().mapToDouble(Sample::minutes).toArray();
        double[] tFit = settled.stream().mapToDouble(Sample::minutes).toArray();
        StringBuilder summary = new StringBuilder();
        Path plots = out.resolve(name);
        double heapSlope = series(plots, summary, "heap", "Heap after GC", "MB", t, samples.stream().mapToDouble(Sample::heapMb).toArray(), from, tFit);
        double rssSlope = series(plots, summary, "rss", "Resident set size", "MB", t, samples.stream().mapToDouble(Sample::rssMb).toArray(), from, tFit);
        series(plots, summary, "threads", "OS threads", "count", t, samples.stream().mapToDouble(Sample::threads).toArray(), from, tFit);
        series(plots, summary, "files", "Open file descriptors", "count", t, samples.stream().mapToDouble(Sample::files).toArray(), from, tFit);
        series(plots, summary, "fps", "Frame rate", "fps", t, samples.stream().mapToDouble(Sample::fps).toArray(), from, tFit);
        summary.append(notes);
        Files.writeString(out.resolve(name + "-summary.txt"), summary);
        System.out.print(summary);

        assertThat(heapSlope * 60).as("heap after GC, MB per hour").isLessThan(HEAP_MB_PER_HOUR);
        assertThat(rssSlope * 60).as("resident set size, MB per hour").isLessThan(RSS_MB_PER_HOUR);
        int threads0 = settled.get(0).threads(), files0 = settled.get(0).files();
        assertThat(settled).allSatisfy(s -> {
            assertThat(s.threads()).as("OS threads at minute %.1f", s.minutes()).isLessThanOrEqualTo(threads0 + THREADS_ABOVE);
            assertThat(s.files()).as("open files at minute %.1f", s.minutes()).isLessThanOrEqualTo(files0 + FILES_ABOVE);
        });
        // the screen kept being drawn all along...
        for (int i = 1; i < samples.size(); i++) assertThat(samples.get(i).frames()).isGreaterThan(samples.get(i - 1).frames());
        // ...and no slower at the end than at the start: the frame rate's median over the last third of the settled
        // run is at least SLOWDOWN_ALLOWED of the first third's (the disturbances lower single samples, which the
        // medians ignore)
        int third = Math.max(1, settled.size() / 3);
        double early = median(settled.subList(0, third).stream().map(Sample::fps).toList());
        double late = median(settled.subList(settled.size() - third, settled.size()).stream().map(Sample::fps).toList());
        assertThat(late).as("median fps of the last third against the first third's %.1f", early).isGreaterThanOrEqualTo(SLOWDOWN_ALLOWED * early);
    }

    /** Plots one series (to {@code prefix}-NAME.png) and adds its line to the summary; returns its slope per minute after the warm-up. */
    private static double series(Path prefix, StringBuilder summary, String name, String title, String unit, double[] t, double[] v, int from,
                                 double[] tFit) throws IOException {
        double[] fit = fit(tFit, Arrays.copyOfRange(v, from, v.length));
        SeriesPlot.write(prefix.resolveSibling(prefix.getFileName() + "-" + name + ".png"), title, unit, t, v, from, fit[0], fit[1]);
        double min = Arrays.stream(v).min().orElse(0), max = Arrays.stream(v).max().orElse(0);
        summary.append(String.format(Locale.ROOT, "%s: first %.1f, last %.1f, min %.1f, max %.1f %s; slope after warm-up %+.3f %s/h%n", title,
                v[0], v[v.length - 1], min, max, unit, fit[0] * 60, unit));
        return fit[0];
    }
}
