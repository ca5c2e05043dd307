package org.treps.web;

import static org.assertj.core.api.Assertions.assertThat;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import com.sun.net.httpserver.HttpServer;
import java.io.IOException;
import java.io.OutputStream;
import java.net.InetSocketAddress;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Base64;
import java.util.List;
import java.util.Map;
import java.util.concurrent.TimeUnit;
import org.treps.io.Json;
import org.treps.model.RgbaImage;

/**
 * The installed Chromium (Debian's {@code chromium}), driven by Node's playwright-core with no browser download:
 * {@code src/test/resources/web/drive.cjs} runs a plan of steps on a page and prints the results as one JSON line.
 * The launcher installs both for {@code ./treps test}; a machine without them skips the browser tests.
 */
public final class Chromium {
    /** The playwright-core the launcher installs (treps, install_playwright). */
    public static final String PLAYWRIGHT_VERSION = "1.66.1";
    static final Path PREFIX = Path.of("target/node").toAbsolutePath();

    private Chromium() {}

    /** Skips the calling test unless node, chromium and playwright-core are there (installing playwright-core if npm is). */
    public static void assumeAvailable() throws IOException, InterruptedException {
        assumeTrue(onPath("node"), "node is not installed: the web page was not opened in a browser (apt-get install nodejs)");
        assumeTrue(onPath("chromium"), "chromium is not installed: the web page was not opened in a browser (apt-get install chromium)");
        npmPackage("playwright-core", PLAYWRIGHT_VERSION);
    }

    /** The folder of npm package {@code name} under target/node, installed there first if missing (skips without npm). */
    public static Path npmPackage(String name, String version) throws IOException, InterruptedException {
        Path folder = PREFIX.resolve("node_modules").resolve(name);
        if (Files.isDirectory(folder)) return folder;
        assumeTrue(onPath("npm"), "npm is not installed, so " + name + " cannot be installed");
        ProcessBuilder npm = new ProcessBuilder("npm", "install", "--prefix", PREFIX.toString(), "--no-audit", "--no-fund",
                "--loglevel=error", name + "@" + version).redirectErrorStream(true);
        npm.environment().put("PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD", "1");
        Process p = npm.start();
        String out = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
        assertThat(p.waitFor(300, TimeUnit.SECONDS) && p.exitValue() == 0).as("npm install " + name + ": " + out).isTrue();
        return folder;
    }

    /** What a plan gave back: the console messages, uncaught errors and one result per step. */
    public record Page(List<Map<String, Object>> console, List<Object> pageErrors, List<Map<String, Object>> results, double firstFrameMs,
                       double navigationToFrameMs) {
        /** Console errors and uncaught exceptions; the browser's own performance warnings do not count. */
        public List<String> errors() {
            List<String> e = new ArrayList<>();
            for (Map<String, Object> m : console) if ("error".equals(m.get("type"))) e.add(String.valueOf(m.get("text")));
            for (Object o : pageErrors) e.add(String.valueOf(o));
            return e;
        }

        public Map<String, Object> result(int i) { return results.get(i); }

        /** Step {@code i}'s frame (a "pixels" step). */
        public RgbaImage image(int i) {
            Map<String, Object> r = results.get(i);
            int w = ((Number) r.get("width")).intValue(), h = ((Number) r.get("height")).intValue();
            byte[] rgba = Base64.getDecoder().decode((String) r.get("rgba"));
            int[] px = new int[w * h];
            for (int k = 0; k < px.length; k++)
                px[k] = 0xff000000 | (rgba[4 * k] & 0xff) << 16 | (rgba[4 * k + 1] & 0xff) << 8 | rgba[4 * k + 2] & 0xff;
            return new RgbaImage(w, h, px);
        }
    }

    /** One step of a plan, e.g. {@code step("mouse", "x", 10, "y", 20)}. */
    public static Map<String, Object> step(String what, Object... more) {
        Object[] all = new Object[more.length + 2];
        all[0] = "do";
        all[1] = what;
        System.arraycopy(more, 0, all, 2, more.length);
        return Json.object(all);
    }

    /** Opens {@code url} in a {@code width x height} viewport, waits for the first frame, then runs {@code steps}. */
    public static Page open(String url, int width, int height, List<Map<String, Object>> steps, List<String> flags, Path scratch)
            throws IOException, InterruptedException {
        Path plan = Files.createTempFile(scratch, "plan", ".json");
        Files.writeString(plan, Json.write(Json.object("playwright", PREFIX.resolve("node_modules/playwright-core").toString(),
                "chromium", chromiumPath(), "url", url, "width", width, "height", height, "steps", steps, "flags", flags)));
        Path script = Path.of("src/test/resources/web/drive.cjs").toAbsolutePath();
        Path log = Files.createTempFile(scratch, "drive", ".out");
        Process p = new ProcessBuilder("node", script.toString(), plan.toString()).redirectOutput(log.toFile())
                .redirectError(ProcessBuilder.Redirect.DISCARD).start();
        if (!p.waitFor(180, TimeUnit.SECONDS)) {
            p.destroyForcibly();
            throw new AssertionError("the browser did not finish the plan in 180 s");
        }
        String out = Files.readString(log, StandardCharsets.UTF_8).trim();
        @SuppressWarnings("unchecked") Map<String, Object> tree = (Map<String, Object>) Json.read(out.isEmpty() ? "{\"fatal\":\"no output\"}" : out);
        if (tree.containsKey("fatal")) throw new AssertionError("the browser run failed: " + tree.get("fatal"));
        @SuppressWarnings("unchecked") Page page = new Page((List<Map<String, Object>>) tree.get("console"), (List<Object>) tree.get("pageErrors"),
                (List<Map<String, Object>>) tree.get("results"), number(tree.get("firstFrameMs")), number(tree.get("navigationToFrameMs")));
        return page;
    }

    /** A number of the results, NaN where the page gave none (a page without the first-frame stamp). */
    private static double number(Object o) { return o instanceof Number n ? n.doubleValue() : Double.NaN; }

    /** A static file server for {@code folder} on the loopback address; close it when done. */
    public static HttpServer serve(Path folder) throws IOException { return serve(folder, Map.of()); }

    /** As {@link #serve(Path)}, with {@code mounts} (a path prefix such as "/three/" to a folder) served beside it. */
    public static HttpServer serve(Path folder, Map<String, Path> mounts) throws IOException {
        HttpServer server = HttpServer.create(new InetSocketAddress("127.0.0.1", 0), 0);
        for (Map.Entry<String, Path> m : mounts.entrySet()) server.createContext(m.getKey(), files(m.getValue(), m.getKey()));
        server.createContext("/", files(folder, "/"));
        server.start();
        return server;
    }

    private static com.sun.net.httpserver.HttpHandler files(Path folder, String prefix) {
        return exchange -> {
            String name = exchange.getRequestURI().getPath().substring(prefix.length());
            Path file = folder.resolve(name.isEmpty() ? "index.html" : name).normalize();
            try (OutputStream body = exchange.getResponseBody()) {
                if (!file.startsWith(folder) || !Files.isRegularFile(file)) {
                    exchange.sendResponseHeaders(404, -1);
                    return;
                }
                String type = name.endsWith(".js") ? "text/javascript; charset=utf-8" : name.endsWith(".html") || name.isEmpty() ? "text/html; charset=utf-8"
                        : name.endsWith(".glb") ? "model/gltf-binary" : "application/octet-stream";
                exchange.getResponseHeaders().set("Content-Type", type);
                exchange.sendResponseHeaders(200, Files.size(file));
                Files.copy(file, body);
            }
        };
    }

    /** The server's address for {@code path}. */
    public static String url(HttpServer server, String path) {
        return "http://127.0.0.1:" + server.getAddress().getPort() + "/" + path;
    }

    /** The browser on the PATH, as Playwright's executablePath (it then downloads none). */
    static String chromiumPath() {
        for (String d : System.getenv().getOrDefault("PATH", "").split(java.io.File.pathSeparator))
            if (!d.isEmpty() && Files.isExecutable(Path.of(d, "chromium"))) return Path.of(d, "chromium").toString();
        throw new IllegalStateException("chromium is not on the PATH");
    }

    static boolean onPath(String tool) {
        for (String d : System.getenv().getOrDefault("PATH", "").split(java.io.File.pathSeparator))
            if (!d.isEmpty() && Files.isExecutable(Path.of(d, tool))) return true;
        return false;
    }
}
