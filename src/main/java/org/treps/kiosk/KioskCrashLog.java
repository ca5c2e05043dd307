package org.treps.kiosk;

import java.lang.management.ManagementFactory;
import java.nio.file.Path;
import com.sun.management.HotSpotDiagnosticMXBean;

/**
 * Where a JVM crash report (hs_err_pidN.log) of this kiosk would go. HotSpot writes it to the working folder unless
 * {@code -XX:ErrorFile} says otherwise, and a flag set at start-up is the only way: ./treps sets it for the kiosk to
 * the kiosk's state folder, beside its log. The kiosk logs the place at start, and warns when it is the working
 * folder (a kiosk started without the launcher), so whoever reads the log after a crash knows where to look.
 */
public final class KioskCrashLog {
    private KioskCrashLog() {}

    /** The -XX:ErrorFile pattern this JVM was started with, or null when it writes crash reports to the working folder. */
    static String errorFile() {
        try {
            String v = ManagementFactory.getPlatformMXBean(HotSpotDiagnosticMXBean.class).getVMOption("ErrorFile").getValue();
            return v == null || v.isBlank() ? null : v;
        } catch (IllegalArgumentException | UnsupportedOperationException e) {
            return null;   // not HotSpot
        }
    }

    /** One log line: where a crash report would be written. */
    public static void report(KioskLog log) {
        String file = errorFile();
        if (file != null) log.info("a JVM crash report would go to " + file);
        else log.warn("a JVM crash report would go to the working folder " + Path.of("").toAbsolutePath()
                + " (start the kiosk through ./treps, or give java -XX:ErrorFile=" + KioskSettings.stateDir().resolve("hs_err_pid%p.log") + ")");
    }
}
