package org.treps.render;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import java.util.stream.Stream;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.treps.io.InputFiles;
import org.treps.io.maps.HeightMapFiles;
import org.treps.model.HeightMap;
import org.treps.render.viewer.CanvasViewer;
import org.treps.render.viewer.Canvases;
import org.treps.render.viewer.LightControls;
import org.treps.render.viewer.Viewers;

/**
 * F5 saves the view state and a snapshot PNG of the same name beside it: onto any file the viewer shows (colour
 * image, normal map, height map, chain file), under either name and through a link, it must be refused in one line
 * with nothing written, and every input left as it was. One off-screen viewer serves every case.
 */
class SnapshotOntoInputTest {
    private static final int W = 48, H = 32;
    @TempDir static Path dir;
    private static CanvasViewer viewer;
    private static LightControls controls;
    private static final List<String> said = new ArrayList<>();

    @BeforeAll static void open() throws Exception {
        Assumptions.assumeTrue(Canvases.displayAvailable(), "Java 3D needs an X display (run under xvfb-run)");
        var colour = TestSurfaces.painting(W, H, 51);
        var normals = TestSurfaces.bumpy(W, H, 52);
        Path[] maps = TestSurfaces.writePngs(dir, colour, normals);
        Files.move(maps[0], dir.resolve("art.png"));
        Files.move(maps[1], dir.resolve("n.png"));
        HeightMapFiles.write(new HeightMap(W, H), dir.resolve("h.png"), 16);
        Files.writeString(dir.resolve("chain.xml"), "<chain/>");
        Files.createSymbolicLink(dir.resolve("link.png"), dir.resolve("art.png"));
        viewer = Viewers.create(Shading.PHONG, Canvases.offScreen(W, H), colour, normals, Lighting.defaults());
        controls = LightControls.attach(viewer, () -> {});
        controls.setMessages(said::add);
        controls.setInputs(InputFiles.of(dir.resolve("art.png"), dir.resolve("n.png"), dir.resolve("h.png"), dir.resolve("chain.xml")));
    }

    @AfterAll static void close() {
        if (viewer != null) viewer.close();
    }

    @Test void f5_onto_each_input_is_one_refused_line_and_changes_nothing() throws Exception {
        // the state's snapshot is the colour image, the normal map, the height map, a link to the colour image;
        // the state file itself is the colour image or the chain; and a state named .png would be its own snapshot
        for (String state : List.of("art.json", "n.json", "h.json", "link.json", "art.png", "chain.xml", "view.png")) {
            Map<String, byte[]> before = files();
            said.clear();
            controls.setStateFile(dir.resolve(state));
            controls.saveState();
            assertThat(said).as(state).singleElement().asString().startsWith("treps: could not save the view: ").doesNotContain("\n")
                    .containsAnyOf("refusing to overwrite an input", "name the view state FILE.json");
            assertThat(files().keySet()).as(state + ": nothing written").isEqualTo(before.keySet());
            for (String name : before.keySet()) assertThat(files().get(name)).as(state + ": " + name).isEqualTo(before.get(name));
        }
    }

    /** The same F5 onto a free name saves both files: the refusals above are not a save that never works. */
    @Test void f5_onto_a_free_name_saves_the_state_and_its_snapshot() {
        said.clear();
        controls.setStateFile(dir.resolve("free.json"));
        controls.saveState();
        assertThat(said).singleElement().asString().contains("saved the view");
        assertThat(dir.resolve("free.json")).isRegularFile();
        assertThat(dir.resolve("free.png")).isRegularFile();
    }

    private static Map<String, byte[]> files() throws Exception {
        Map<String, byte[]> m = new TreeMap<>();
        try (Stream<Path> files = Files.list(dir)) {
            for (Path p : files.filter(p -> !p.getFileName().toString().startsWith("free.")).toList())
                m.put(p.getFileName().toString(), Files.readAllBytes(p));
        }
        return m;
    }
}
