package org.treps.robustness;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;

/** Runs a main class in a child JVM on this test's class path with a capped heap, for memory bounds and kills. */
record ChildJvm(int code, String output) {
    static ChildJvm run(int heapMb, String mainClass, String... args) throws IOException, InterruptedException {
        Process p = start(heapMb, mainClass, args).redirectErrorStream(true).start();
        byte[] out = p.getInputStream().readAllBytes();
        if (!p.waitFor(5, TimeUnit.MINUTES)) {
            p.destroyForcibly();
            throw new IllegalStateException(mainClass + " did not finish");
        }
        return new ChildJvm(p.exitValue(), new String(out, StandardCharsets.UTF_8));
    }

    static ProcessBuilder start(int heapMb, String mainClass, String... args) {
        List<String> cmd = new ArrayList<>();
        cmd.add(Path.of(System.getProperty("java.home"), "bin", "java").toString());
        cmd.add("-Xmx" + heapMb + "m");
        cmd.add("-Djava.awt.headless=true");
        cmd.add("-cp");
        cmd.add(System.getProperty("java.class.path"));
        cmd.add(mainClass);
        cmd.addAll(List.of(args));
        return new ProcessBuilder(cmd);
    }
}
