package org.treps.web;

import static org.assertj.core.api.Assertions.assertThat;

import com.sun.net.httpserver.HttpServer;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.treps.cli.Cli;
import org.treps.model.RgbaImage;

/** The sample's page in a real Chromium: from a static server and from file://, with no console error. */
class WebSamplePageTest {
    @TempDir static Path dir;
    static Path page;

    @BeforeAll static void export() throws Exception {
        Chromium.assumeAvailable();
        page = dir.resolve("chelsea");
        Cli r = Cli.run("web", WebCommandTest.SAMPLE, "--out", page.toString());
        assertThat(r.code()).as(r.toString()).isZero();
    }

    private static final List<java.util.Map<String, Object>> STEPS = List.of(
            Chromium.step("view"), Chromium.step("compileAll"), Chromium.step("pixels"));

    @Test void loadsFromAStaticServer() throws Exception {
        HttpServer server = Chromium.serve(page);
        try {
            check(Chromium.open(Chromium.url(server, "index.html"), 640, 480, STEPS, List.of(), dir));
        } finally {
            server.stop(0);
        }
    }

    @Test void loadsFromFile() throws Exception {
        check(Chromium.open(page.resolve("index.html").toUri().toString(), 640, 480, STEPS, List.of(), dir));
    }

    private static void check(Chromium.Page p) {
        assertThat(p.errors()).as("console errors and uncaught exceptions").isEmpty();
        assertThat(p.result(0).get("view")).isEqualTo("light=0.3,0.3,0.6&shader=phong&mode=default&zoom=1");
        assertThat(p.result(0).get("hash")).isEqualTo("#light=0.3,0.3,0.6&shader=phong&mode=default&zoom=1");
        assertThat((List<?>) p.result(1).get("failures")).as("every model, mode and relief switch compiles").isEmpty();
        // the painting fills the 640x480 viewport (same aspect), lit: not the clear colour, not black
        RgbaImage frame = p.image(2);
        assertThat(frame.width()).isEqualTo(640);
        int lit = 0;
        for (int px : frame.pixels()) if ((px & 0xffffff) != 0x161616 && (px & 0xffffff) != 0) lit++;
        assertThat(lit).isGreaterThan(frame.pixels().length * 9 / 10);
    }
}
