package org.treps.robustness;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Map;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.treps.cli.Cli;
import org.treps.compose.SyntheticPaintings;
import org.treps.io.ImageFiles;
import org.treps.io.chain.ChainFiles;
import org.treps.io.chain.ChainPresets;

/**
 * Outputs aimed at a command's own inputs — the colour image and atlas pages of a stroke painting, a link to the
 * chain file, the image of a plain-image painting, a hard link to it — are refused with exit 3 and a message
 * naming both paths, and every input stays byte-identical (the bug: {@code build FOLDER --height
 * FOLDER/painting.png} replaced the colour image).
 */
class OutputOntoInputTest {
    @TempDir Path dir;
    private Path folder;
    private Path chain;
    private Map<Path, byte[]> before;

    @BeforeEach void paintingAndChain() {
        folder = TestPaintings.smallFolder(dir, "small");
        chain = dir.resolve("fast.chain.xml");
        ChainFiles.write(ChainPresets.load("fast"), chain);
        before = TestPaintings.snapshot(dir);
    }

    private void refusedAndUnchanged(Cli r, Path target, Path input) {
        assertThat(r.code()).as(r.toString()).isEqualTo(3);
        assertThat(r.errLines()).as(r.err()).hasSize(1);
        assertThat(r.errLines().get(0)).startsWith("treps: ").contains("refusing to overwrite an input")
                .contains(target.toString()).contains(input.getFileName().toString()).doesNotContain("Exception");
        Map<Path, byte[]> after = TestPaintings.snapshot(dir);
        assertThat(after.keySet()).isEqualTo(before.keySet());
        for (Path p : before.keySet()) assertThat(after.get(p)).as(p.toString()).isEqualTo(before.get(p));
    }

    @ParameterizedTest
    @ValueSource(strings = {"--height", "--normal"})
    void build_onto_the_colour_image_is_refused(String option) {
        Path target = folder.resolve("painting.png");
        refusedAndUnchanged(Cli.run("build", folder.toString(), option, target.toString()), target, target);
    }

    @Test void build_onto_an_atlas_page_is_refused() {
        Path page = atlasPage();
        refusedAndUnchanged(Cli.run("build", folder.resolve("painting.xml").toString(), "--normal", page.toString()), page, page);
    }

    @Test void build_onto_a_symlink_to_the_chain_file_is_refused() throws IOException {
        Path link = Files.createSymbolicLink(dir.resolve("link.png"), chain.getFileName());
        before = TestPaintings.snapshot(dir);
        refusedAndUnchanged(Cli.run("build", folder.toString(), "--chain", chain.toString(), "--height", link.toString()), link, chain);
        assertThat(Files.isSymbolicLink(link)).isTrue();
    }

    @Test void build_onto_a_plain_image_painting_or_a_hard_link_to_it_is_refused() throws IOException {
        Path png = dir.resolve("photo.png");
        ImageFiles.writePng(SyntheticPaintings.small().colour(), png);
        Path hard = Files.createLink(dir.resolve("hard.png"), png);
        before = TestPaintings.snapshot(dir);
        refusedAndUnchanged(Cli.run("build", png.toString(), "--height", png.toString()), png, png);
        refusedAndUnchanged(Cli.run("build", png.toString(), "--normal", hard.toString()), hard, png);
        refusedAndUnchanged(Cli.run("build", png.toString(), "--height", dir.resolve("sub/../photo.png").toString()),
                dir.resolve("sub/../photo.png"), png);
    }

    @Test void render_onto_an_atlas_page_is_refused() {
        Path page = atlasPage();
        refusedAndUnchanged(Cli.run("render", folder.toString(), "--chain", "fast", "--out", page.toString()), page, page);
    }

    private Path atlasPage() {
        try (var files = Files.list(folder)) {
            return files.filter(p -> p.getFileName().toString().startsWith("strokes")).findFirst().orElseThrow();
        } catch (IOException e) {
            throw new java.io.UncheckedIOException(e);
        }
    }
}
