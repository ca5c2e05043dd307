package org.treps.bench.render;

import java.awt.EventQueue;
import java.awt.Frame;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.locks.LockSupport;
import org.jogamp.java3d.View;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Fork;
import org.openjdk.jmh.annotations.Level;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Param;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.TearDown;
import org.openjdk.jmh.annotations.Warmup;
import org.treps.render.Light;
import org.treps.render.Lighting;
import org.treps.render.Shading;
import org.treps.render.viewer.CanvasViewer;
import org.treps.render.viewer.Canvases;
import org.treps.render.viewer.Viewers;

/**
 * Frames per second of the Java 3D viewer, on screen (run under xvfb-run with a 1920x1080 screen): an undecorated
 * 1920x1080 window showing a 4096x4096 canvas; one operation waits for Java 3D's free-running renderer to
 * finish its next frame.
 */
@State(Scope.Thread)
@BenchmarkMode(Mode.Throughput)
@OutputTimeUnit(TimeUnit.SECONDS)
@Fork(value = 1, jvmArgsAppend = {"-Xmx4g", "-Djava.awt.headless=false",
        "--add-exports", "java.base/java.lang=ALL-UNNAMED", "--add-exports", "java.desktop/sun.awt=ALL-UNNAMED",
        "--add-exports", "java.desktop/sun.java2d=ALL-UNNAMED", "--add-opens", "java.desktop/sun.awt=ALL-UNNAMED",
        "--add-opens", "java.desktop/sun.java2d=ALL-UNNAMED", "--add-opens", "java.desktop/java.awt=ALL-UNNAMED"})
@Warmup(iterations = 2, time = 2)
@Measurement(iterations = 3, time = 3)
public class Java3DFrameRateBenchmark {
    @Param({"flat", "gouraud", "phong", "blinn-phong", "cook-torrance"})
    String shader;

    private CanvasViewer viewer;
    private Frame frame;
    private View view;

    @Setup(Level.Trial) public void open() throws Exception {
        Lighting lighting = Lighting.defaults().withLights(List.of(Light.white(0.3, 0.3, 0.6), Light.warm(0.8, 0.7, 0.4)));
        viewer = Viewers.create(Shading.parse(shader), Canvases.onScreen(), BenchCanvas.colour(), BenchCanvas.normals(), lighting);
        EventQueue.invokeAndWait(() -> {
            frame = new Frame("bench");
            frame.setUndecorated(true);
            frame.add(viewer.canvas());
            frame.setBounds(0, 0, BenchCanvas.FRAME_W, BenchCanvas.FRAME_H);
            frame.setVisible(true);
        });
        view = viewer.canvas().getView();
        long start = System.nanoTime();
        while (view.getFrameNumber() < 3 && System.nanoTime() - start < 60e9) LockSupport.parkNanos(1_000_000);
    }

    @TearDown(Level.Trial) public void close() throws Exception {
        viewer.close();
        EventQueue.invokeAndWait(frame::dispose);
    }

    @Benchmark public long nextFrame() {
        long n = view.getFrameNumber();
        while (view.getFrameNumber() == n) LockSupport.parkNanos(100_000);
        return n;
    }
}
