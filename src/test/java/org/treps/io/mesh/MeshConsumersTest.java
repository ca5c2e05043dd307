package org.treps.io.mesh;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.offset;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.treps.cli.Cli;

/**
 * The meshes opened by the tools people use next: the Khronos glTF-Validator (npm gltf-validator, installed
 * into target/node by {@code ./treps test}, or here when missing) must report 0 errors for the GLB, and
 * Blender 3.4, headless, must import the STL, OBJ and GLB at the size asked for, with the OBJ's and GLB's
 * colour image and normal map wired into the material. Skipped only where node or blender is absent.
 */
class MeshConsumersTest {
    static final String VALIDATOR_VERSION = "2.0.0-dev.3.10";
    @TempDir Path dir;

    private Path glbOfDome() throws IOException {
        Path out = dir.resolve("dome.glb");
        Cli r = Cli.run("mesh", MeshExportTest.domePng(dir).toString(), "--out", out.toString(), "--error", "0.01", "--width-mm", "120");
        assertThat(r.code()).as(r.toString()).isZero();
        return out;
    }

    @Test void the_glb_passes_the_khronos_gltf_validator() throws Exception {
        assumeTrue(onPath("node"), "node is not installed: the GLB was not validated (apt-get install nodejs)");
        Path prefix = Path.of("target/node").toAbsolutePath();
        if (!Files.isDirectory(prefix.resolve("node_modules/gltf-validator"))) {
            assumeTrue(onPath("npm"), "npm is not installed, so gltf-validator cannot be installed");
            Run npm = run(List.of("npm", "install", "--prefix", prefix.toString(), "--no-audit", "--no-fund", "gltf-validator@" + VALIDATOR_VERSION), 300);
            assertThat(npm.code).as("npm install gltf-validator: " + npm.output).isZero();
        }
        Path script = Path.of("src/test/resources/consumers/validate-gltf.js").toAbsolutePath();
        for (Path glb : List.of(glbOfDome(), glbOfDome("varnished.glb", "--varnish", "0.8"))) {
            Run v = run(List.of("node", script.toString(), prefix.toString(), glb.toString()), 120);
            assertThat(v.code).as(v.output).isZero();
            // no warning either: the tangents are in the file, so no viewer has to make its own
            assertThat(v.output).as(v.output).contains("\"errors\":0").contains("\"warnings\":0");
        }
    }

    private Path glbOfDome(String name, String... more) throws IOException {
        Path out = dir.resolve(name);
        List<String> args = new ArrayList<>(List.of("mesh", MeshExportTest.domePng(dir).toString(), "--out", out.toString(), "--error", "0.01", "--width-mm", "120"));
        args.addAll(List.of(more));
        Cli r = Cli.run(args.toArray(new String[0]));
        assertThat(r.code()).as(r.toString()).isZero();
        return out;
    }

    /**
     * three.js's GLTFLoader (npm three) in the same Chromium as the web page's tests reads the material whole (occlusion,
     * roughness texture, tangents, the clear coat) and the coat visibly brightens the highlight against the same GLB without it.
     */
    @Test void three_js_draws_the_glb_and_its_clear_coat_brightens_the_highlight() throws Exception {
        org.treps.web.Chromium.assumeAvailable();
        Path three = org.treps.web.Chromium.npmPackage("three", THREE_VERSION);
        Path site = Files.createDirectories(dir.resolve("site"));
        Files.copy(Path.of("src/test/resources/web/three-glb.html"), site.resolve("index.html"));
        Files.copy(glbOfDome("coat.glb", "--varnish", "1", "--base-mm", "0"), site.resolve("coat.glb"));
        Files.copy(glbOfDome("plain.glb", "--base-mm", "0"), site.resolve("plain.glb"));
        com.sun.net.httpserver.HttpServer server = org.treps.web.Chromium.serve(site, java.util.Map.of("/three/", three));
        org.treps.model.RgbaImage[] frames = new org.treps.model.RgbaImage[2];
        try {
            String[] names = {"coat", "plain"};
            for (int i = 0; i < 2; i++) {
                org.treps.web.Chromium.Page p = org.treps.web.Chromium.open(org.treps.web.Chromium.url(server, "index.html?glb=" + names[i] + ".glb"),
                        320, 240, List.of(org.treps.web.Chromium.step("evaluate", "expression", "window.glbMaterial"),
                                org.treps.web.Chromium.step("pixels")), List.of(), dir);
                assertThat(p.errors()).as(names[i]).isEmpty();
                @SuppressWarnings("unchecked") java.util.Map<String, Object> m = (java.util.Map<String, Object>) p.result(0).get("value");
                assertThat(m).as(names[i]).containsEntry("aoMap", true).containsEntry("roughnessMap", true).containsEntry("normalMap", true)
                        .containsEntry("tangents", true);
                if (i == 0) assertThat(m).containsEntry("type", "MeshPhysicalMaterial");   // the coat needs three's physical material
                assertThat(((Number) m.get("clearcoat")).doubleValue()).as(names[i] + " clear coat").isEqualTo(i == 0 ? 1.0 : 0.0);
                frames[i] = p.image(1);
            }
        } finally {
            server.stop(0);
        }
        double coat = 0, plain = 0, brightest = 0;
        for (int k = 0; k < frames[0].pixels().length; k++) {
            double a = luma(frames[0].pixels()[k]), b = luma(frames[1].pixels()[k]);
            coat += a;
            plain += b;
            brightest = Math.max(brightest, a - b);
        }
        assertThat(plain).as("the uncoated mesh is drawn").isGreaterThan(frames[1].pixels().length * 10.0);
        assertThat(brightest).as("the coat's highlight over the bare paint, levels").isGreaterThan(40);
        assertThat(coat).as("the coat only adds light").isGreaterThan(plain);
    }

    static final String THREE_VERSION = "0.188.0";

    private static double luma(int p) { return 0.2126 * (p >> 16 & 0xff) + 0.7152 * (p >> 8 & 0xff) + 0.0722 * (p & 0xff); }

    @ParameterizedTest
    @ValueSource(strings = {"stl", "obj", "glb"})
    void blender_imports_the_mesh_at_the_size_asked_for(String format) throws Exception {
        assumeTrue(onPath("blender"), "blender is not installed: the meshes were not imported (apt-get install blender)");
        Path out = dir.resolve("dome." + format);
        Cli r = Cli.run("mesh", MeshExportTest.domePng(dir).toString(), "--out", out.toString(), "--error", "0.02",
                "--width-mm", "120", "--depth-mm", "3", "--base-mm", "1.5");
        assertThat(r.code()).as(r.toString()).isZero();
        double top = MeshChecks.bounds(MeshExportTest.read(out))[5];
        Path script = Path.of("src/test/resources/consumers/blender_import.py").toAbsolutePath();
        Run b = run(List.of("blender", "-b", "--factory-startup", "--python-exit-code", "1", "--python", script.toString(), "--", out.toString()), 300);
        assertThat(b.code).as(b.output).isZero();
        Matcher m = Pattern.compile("TREPS (\\{.*})").matcher(b.output);
        assertThat(m.find()).as(b.output).isTrue();
        String json = m.group(1);
        double[] dims = numbers(json, "dimensions");
        // STL and OBJ keep TRePS's Z-up axes; Blender's glTF importer turns glTF's Y-up into Z-up: (x, y, z) -> (x, -z, y)
        double[] expected = format.equals("glb") ? new double[] {120, top, 90} : new double[] {120, 90, top};
        for (int i = 0; i < 3; i++) assertThat(dims[i]).as("dimension %d of %s", i, json).isCloseTo(expected[i], offset(1e-3));
        assertThat(numbers(json, "triangles")[0]).isEqualTo(MeshExportTest.read(out).triangles());
        if (!format.equals("stl")) {
            assertThat(json).contains("\"to\": [\"BSDF_PRINCIPLED.Base Color\"]").contains("\"to\": [\"NORMAL_MAP.Color\"]")
                    .contains("\"size\": [" + MeshExportTest.W + ", " + MeshExportTest.H + "]");
        }
    }

    private static double[] numbers(String json, String key) {
        Matcher m = Pattern.compile("\"" + key + "\": \\[?([-0-9.eE, ]+)\\]?").matcher(json);
        assertThat(m.find()).as(key + " in " + json).isTrue();
        return java.util.Arrays.stream(m.group(1).split(",")).map(String::trim).filter(x -> !x.isEmpty()).mapToDouble(Double::parseDouble).toArray();
    }

    private record Run(int code, String output) {}

    private Run run(List<String> command, int seconds) throws IOException, InterruptedException {
        Path log = dir.resolve("tool.log");
        Process p = new ProcessBuilder(new ArrayList<>(command)).redirectErrorStream(true).redirectOutput(log.toFile()).start();
        if (!p.waitFor(seconds, TimeUnit.SECONDS)) {
            p.destroyForcibly();
            throw new AssertionError(command.get(0) + " did not finish in " + seconds + " s: " + Files.readString(log, StandardCharsets.UTF_8));
        }
        return new Run(p.exitValue(), Files.readString(log, StandardCharsets.UTF_8));
    }

    static boolean onPath(String tool) {
        String path = System.getenv().getOrDefault("PATH", "");
        for (String d : path.split(java.io.File.pathSeparator))
            if (!d.isEmpty() && Files.isExecutable(Path.of(d, tool))) return true;
        return false;
    }

}
