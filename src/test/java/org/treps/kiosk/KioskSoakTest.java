package org.treps.kiosk;

import static org.assertj.core.api.Assertions.assertThat;

import com.sun.tools.attach.VirtualMachine;
import java.io.IOException;
import java.lang.management.ManagementFactory;
import java.lang.management.MemoryMXBean;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.TimeUnit;
import java.util.stream.Stream;
import javax.management.MBeanServerConnection;
import javax.management.remote.JMXConnector;
import javax.management.remote.JMXConnectorFactory;
import javax.management.remote.JMXServiceURL;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.treps.render.viewer.Canvases;

/**
 * The kiosk left running: a real locked kiosk process replays a recording in a loop (and loses its camera once a
 * minute for a few seconds, so the healing path runs too) for {@code treps.soak.minutes} (10 by default, an hour
 * with -Pheavy). Every 30 s it is sampled from outside: heap after a full GC (through JMX), resident set size,
 * OS threads and open file descriptors (from /proc), and the frame rate from its status file. Not in the default
 * suite: {@code scripts/soak-kiosk.sh} or {@code mvn -Psoak test} runs it. It fails on a trend, fitted by least
 * Theil-Sen line after a warm-up (JIT, Java 3D's caches, malloc arenas): see docs/performance.md for the thresholds and
 * why they mean "no leak".
 */
class KioskSoakTest {
    /** Heap after GC may rise at most this much per hour: 4 MB/h is 0.7 GB a week, caught; one event object per frame is 20 MB/h. */
    static final double HEAP_MB_PER_HOUR = 4;
    /** Native memory is noisier (malloc arenas, llvmpipe's caches); 20 MB/h still catches one leaked frame a second (280 MB/h). */
    static final double RSS_MB_PER_HOUR = 20;
    /** Threads and file descriptors must come back: at most this many above the first sample after the warm-up, ever. */
    static final int THREADS_ABOVE = 2, FILES_ABOVE = 4;
    /** The late frame rate may be this fraction of the early one: below it, the kiosk is slowing down. */
    static final double SLOWDOWN_ALLOWED = 0.8;
    @TempDir Path dir;

    record Sample(double minutes, double heapMb, double rssMb, int threads, int javaThreads, int files, double fps, long frames) {}

    @Test void aLoopedKioskNeitherGrowsNorSlowsDown() throws Exception {
        Assumptions.assumeTrue(Canvases.displayAvailable(), "the kiosk needs an X display (run under xvfb-run)");
        double minutes = Double.parseDouble(System.getProperty("treps.soak.minutes", "10"));
        if (Boolean.getBoolean("treps.test.heavy")) minutes = Math.max(minutes, 60);
        double every = Double.parseDouble(System.getProperty("treps.soak.sample.seconds", "30"));
        double warmUp = Math.min(2, minutes / 4);
        List<Sample> samples = new ArrayList<>();
        Path out = Files.createDirectories(Path.of("target", "soak"));
        try (KioskProcess k = KioskProcess.start(dir)) {
            k.awaitLog("window open: ", 0, 300);
            k.awaitLog("head tracking is on", 0, 120);
            VirtualMachine vm = VirtualMachine.attach(Long.toString(k.process.pid()));
            String address = vm.startLocalManagementAgent();
            try (JMXConnector jmx = JMXConnectorFactory.connect(new JMXServiceURL(address))) {
                MBeanServerConnection server = jmx.getMBeanServerConnection();
                MemoryMXBean memory = ManagementFactory.newPlatformMXBeanProxy(server, ManagementFactory.MEMORY_MXBEAN_NAME, MemoryMXBean.class);
                java.lang.management.ThreadMXBean threads = ManagementFactory.newPlatformMXBeanProxy(server, ManagementFactory.THREAD_MXBEAN_NAME,
                        java.lang.management.ThreadMXBean.class);
                long start = System.nanoTime();
                int lines = 0;
                for (int i = 0; ; i++) {
                    // the sampling schedule: one sample every `every` seconds of the run
                    long due = start + (long) (i * every * 1e9);
                    long wait = due - System.nanoTime();
                    if (wait > 0) TimeUnit.NANOSECONDS.sleep(wait);
                    double t = (System.nanoTime() - start) / 60e9;
                    memory.gc();
                    double heap = memory.getHeapMemoryUsage().getUsed() / 1048576.0;
                    String status = k.awaitStatus(s -> true, 10);
                    samples.add(new Sample(t, heap, procStatus(k.process.pid(), "VmRSS") / 1024.0, procStatus(k.process.pid(), "Threads"),
                            threads.getThreadCount(), openFiles(k.process.pid()), Double.parseDouble(KioskProcess.field(status, "fps")),
                            Long.parseLong(KioskProcess.field(status, "frames"))));
                    if (t >= minutes) break;
                    // once a minute the camera goes for a moment, and comes back
                    if (i % 2 == 1) lines = unplugAndReplug(k, lines);
                }
            }
            vm.detach();
            k.process.destroy();
            assertThat(k.process.waitFor(10, TimeUnit.SECONDS)).isTrue();
            assertThat(k.process.exitValue()).isZero();
        }
        report(samples, warmUp, out);
    }

    private static int unplugAndReplug(KioskProcess k, int after) throws IOException, InterruptedException {
        Path away = k.dir.resolve("unplugged");
        Files.move(k.frames, away);
        KioskProcess.LogLine off = k.awaitLog("head tracking is off", after, 30);
        Files.move(away, k.frames);
        return k.awaitLog("head tracking is on", off.index(), 30).index();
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

    private static double median(List<Double> v) {
        if (v.isEmpty()) return 0;
        List<Double> s = v.stream().sorted().toList();
        int n = s.size();
        return n % 2 == 1 ? s.get(n / 2) : (s.get(n / 2 - 1) + s.get(n / 2)) / 2;
    }

    private static void report(List<Sample> samples, double warmUp, Path out) throws IOException {
        StringBuilder csv = new StringBuilder("minutes,heap_after_gc_mb,rss_mb,os_threads,java_threads,open_files,fps,frames\n");
        for (Sample s : samples)
            csv.append(String.format(Locale.ROOT, "%.2f,%.2f,%.1f,%d,%d,%d,%.1f,%d%n", s.minutes(), s.heapMb(), s.rssMb(), s.threads(),
                    s.javaThreads(), s.files(), s.fps(), s.frames()));
        Files.writeString(out.resolve("kiosk-soak.csv"), csv);
        int from = 0;
        while (from < samples.size() - 1 && samples.get(from).minutes() < warmUp) from++;
        List<Sample> settled = samples.subList(from, samples.size());
        double[] t = samples.stream().mapToDouble(Sample::minutes).toArray();
        double[] tFit = settled.stream().mapToDouble(Sample::minutes).toArray();
        StringBuilder summary = new StringBuilder();
        double heapSlope = series(out, summary, "heap", "Heap after GC", "MB", t, samples.stream().mapToDouble(Sample::heapMb).toArray(), from, tFit);
        double rssSlope = series(out, summary, "rss", "Resident set size", "MB", t, samples.stream().mapToDouble(Sample::rssMb).toArray(), from, tFit);
        series(out, summary, "threads", "OS threads", "count", t, samples.stream().mapToDouble(Sample::threads).toArray(), from, tFit);
        series(out, summary, "files", "Open file descriptors", "count", t, samples.stream().mapToDouble(Sample::files).toArray(), from, tFit);
        series(out, summary, "fps", "Frame rate", "fps", t, samples.stream().mapToDouble(Sample::fps).toArray(), from, tFit);
        Files.writeString(out.resolve("kiosk-soak-summary.txt"), summary);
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
        // run is at least SLOWDOWN_ALLOWED of the first third's (the name promises it; the camera's one-minute gaps
        // lower single samples, which the medians ignore)
        int third = Math.max(1, settled.size() / 3);
        double early = median(settled.subList(0, third).stream().map(Sample::fps).toList());
        double late = median(settled.subList(settled.size() - third, settled.size()).stream().map(Sample::fps).toList());
        assertThat(late).as("median fps of the last third against the first third's %.1f", early).isGreaterThanOrEqualTo(SLOWDOWN_ALLOWED * early);
    }

    /** Plots one series and adds its line to the summary; returns its slope per minute after the warm-up. */
    private static double series(Path out, StringBuilder summary, String name, String title, String unit, double[] t, double[] v, int from,
                                 double[] tFit) throws IOException {
        double[] fit = fit(tFit, java.util.Arrays.copyOfRange(v, from, v.length));
        SeriesPlot.write(out.resolve("kiosk-soak-" + name + ".png"), title, unit, t, v, from, fit[0], fit[1]);
        double min = java.util.Arrays.stream(v).min().orElse(0), max = java.util.Arrays.stream(v).max().orElse(0);
        summary.append(String.format(Locale.ROOT, "%s: first %.1f, last %.1f, min %.1f, max %.1f %s; slope after warm-up %+.3f %s/h%n", title,
                v[0], v[v.length - 1], min, max, unit, fit[0] * 60, unit));
        return fit[0];
    }
}
