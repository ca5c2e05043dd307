package org.treps.robustness;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;

import java.io.IOException;
import java.io.OutputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.treps.cli.Cli;
import org.treps.compose.SyntheticPaintings;
import org.treps.model.YAxis;
import org.treps.io.ImageFiles;
import org.treps.io.PaintingFiles;
import org.treps.io.chain.ChainFiles;
import org.treps.io.maps.HeightMapFiles;
import org.treps.io.maps.NormalMapFiles;
import org.treps.model.BadInputException;

/**
 * Hostile stroke files, chain files and images, through the library and the command line: each is refused with
 * the project's one-line error (exit 3), in bounded time, without following entities (a named pipe stands in
 * for the secret file: reading it would hang the test). Fixtures: src/test/resources/hostile/ (README.md) and,
 * by reference, the io layer's src/test/resources/strokefiles/ and chain/.
 */
class HostileInputTest {
    private static final Duration LIMIT = Duration.ofSeconds(20);
    @TempDir static Path shared;
    private static Path fifo;
    @TempDir Path dir;

    @BeforeAll static void makeFifo() {
        fifo = HostileFiles.fifo(shared);
    }

    /** Unblocks any reader a failing test left on the pipe. */
    @AfterAll static void releaseFifo() throws IOException {
        Thread t = new Thread(() -> {
            try (OutputStream out = Files.newOutputStream(fifo)) {
                out.write('x');
            } catch (IOException ignored) {
                // nobody was reading: the usual case
            }
        });
        t.setDaemon(true);
        t.start();
    }

    private static void refusedInOneLine(Cli r, String... fragments) {
        assertThat(r.code()).as(r.toString()).isEqualTo(3);
        assertThat(r.errLines()).as(r.err()).hasSize(1);
        assertThat(r.errLines().get(0)).startsWith("treps: ").doesNotContain("Exception").hasSizeLessThan(600).contains(fragments);
    }

    @ParameterizedTest
    @ValueSource(strings = {
            "/hostile/stroke-xxe-fifo.xml", "/hostile/stroke-parameter-entity.xml", "/hostile/stroke-doctype-lowercase-utf16.xml",
            "/hostile/stroke-latin1-declared-utf8.xml", "/hostile/stroke-encoding-unknown.xml", "/hostile/stroke-huge-attribute.xml",
            "/hostile/stroke-id-int-max-plus-one.xml", "/hostile/stroke-atlas-id-below-int-min.xml", "/hostile/stroke-size-overflow.xml",
            "/hostile/stroke-truncated-in-attribute.xml", "/hostile/stroke-image-dotdot.xml", "/hostile/stroke-image-absolute.xml",
            "/hostile/stroke-image-symlink.xml", "/hostile/stroke-atlas-symlinked-folder.xml",
            "/strokefiles/xxe-external-entity.xml", "/strokefiles/xxe-external-dtd.xml", "/strokefiles/billion-laughs.xml",
            "/strokefiles/malformed-truncated.xml", "/strokefiles/malformed-unclosed-tag.xml", "/strokefiles/id-out-of-range.xml",
            "/strokefiles/name-parent-escape.xml", "/strokefiles/name-nested-parent-escape.xml", "/strokefiles/name-absolute.xml",
            "/strokefiles/symlink-escape.xml", "/strokefiles/atlas-page-huge-header.xml", "/strokefiles/atlas-file-not-an-image.xml",
            "/strokefiles/painting-size-huge.xml"})
    void hostile_stroke_files_are_refused(String fixture) {
        Path folder = HostileFiles.strokeFolder(dir, "painting", fixture, fifo);
        assertTimeoutPreemptively(LIMIT, () -> {
            assertThatThrownBy(() -> PaintingFiles.open(folder)).isInstanceOf(BadInputException.class)
                    .hasMessageContaining("painting.xml").hasMessageNotContaining("root:");
            refusedInOneLine(Cli.run("info", folder.toString()), "painting.xml");
        }, fixture);
        if (fixture.contains("latin1")) assertThat(Cli.run("info", folder.toString()).err()).contains("not valid UTF-8");
    }

    @ParameterizedTest
    @ValueSource(strings = {
            "/hostile/chain-xxe-fifo.xml", "/hostile/chain-parameter-entity.xml", "/hostile/chain-billion-laughs-lowercase.xml",
            "/hostile/chain-xinclude.xml", "/hostile/chain-truncated.xml", "/hostile/chain-latin1.xml", "/hostile/chain-utf16-bom.xml",
            "/hostile/chain-huge-attribute.xml", "/hostile/chain-huge-value.xml", "/hostile/chain-number-overflow.xml", "/hostile/chain-alpha-nan.xml",
            "/hostile/chain-version-overflow.xml",
            "/chain/xxe.xml", "/chain/billion-laughs.xml", "/chain/external-dtd.xml", "/chain/utf16-doctype.xml"})
    void hostile_chain_files_are_refused(String fixture) throws IOException {
        Path chain = Files.write(dir.resolve("chain.xml"), HostileFiles.prepare(fixture, fifo, HostileFiles.HUGE_CHAIN_CHARS));
        Path png = dir.resolve("photo.png");
        ImageFiles.writePng(SyntheticPaintings.generate(16, 12, 0, 8, 1).colour(), png);
        Path out = dir.resolve("h.png");
        assertTimeoutPreemptively(LIMIT, () -> {
            assertThatThrownBy(() -> ChainFiles.read(chain)).isInstanceOf(BadInputException.class).hasMessageStartingWith(chain.toString());
            refusedInOneLine(Cli.run("build", png.toString(), "--chain", chain.toString(), "--height", out.toString()), "chain.xml");
        }, fixture);
        assertThat(out).doesNotExist();
        if (fixture.contains("huge-attribute")) assertThatThrownBy(() -> ChainFiles.read(chain)).hasMessageContaining("unknown filter");
    }

    @ParameterizedTest
    @ValueSource(strings = {"map-truncated.png", "map-header-100000x100000.png", "map-header-20000x20000.png", "map-zero-byte.png",
            "map-text-named.png", "map-signature-only.png"})
    void hostile_images_are_refused_by_every_reader(String name) throws IOException {
        Path bad = Files.write(dir.resolve(name), HostileFiles.resource("/hostile/" + name));
        Path good = dir.resolve("colour.png"), out = dir.resolve("lit.png");
        ImageFiles.writePng(SyntheticPaintings.generate(96, 64, 0, 8, 1).colour(), good);
        long heapBefore = usedHeap();
        assertTimeoutPreemptively(LIMIT, () -> {
            for (Runnable read : List.<Runnable>of(() -> NormalMapFiles.read(bad, 96, 64, YAxis.UP), () -> HeightMapFiles.read(bad, 96, 64),
                    () -> PaintingFiles.open(bad), () -> ImageFiles.read(bad)))
                assertThatThrownBy(read::run).isInstanceOf(BadInputException.class).hasMessageStartingWith(bad.toString());
            refusedInOneLine(Cli.run("render", "--colour", good.toString(), "--normal", bad.toString(), "--out", out.toString()), name);
            refusedInOneLine(Cli.run("render", "--colour", bad.toString(), "--normal", good.toString(), "--out", out.toString()), name);
            refusedInOneLine(Cli.run("build", bad.toString(), "--height", out.toString()), name);
        }, name);
        assertThat(usedHeap() - heapBefore).as("refused before allocating the declared pixels").isLessThan(256L << 20);
        assertThat(out).doesNotExist();
    }

    @Test void a_jpeg_named_png_is_read_by_its_content() throws IOException {
        Path jpeg = Files.write(dir.resolve("normal_gl.png"), HostileFiles.resource("/hostile/map-jpeg-named.png"));
        assertThat(TestPaintings.tiltFromFlat(NormalMapFiles.read(jpeg, 96, 64, YAxis.UP))).isLessThan(2 / 127.5);
        assertThat(PaintingFiles.open(jpeg).width()).isEqualTo(96);
    }

    @Test void entity_expansion_is_refused_inside_a_64_mb_heap() throws Exception {
        Path folder = HostileFiles.strokeFolder(dir, "laughs", "/strokefiles/billion-laughs.xml", fifo);
        Path chain = Files.write(dir.resolve("laughs.xml"), HostileFiles.resource("/hostile/chain-billion-laughs-lowercase.xml"));
        Path png = dir.resolve("photo.png");
        ImageFiles.writePng(SyntheticPaintings.generate(16, 12, 0, 8, 1).colour(), png);
        assertThat(ChildJvm.run(64, "org.treps.cli.Main", "info", folder.toString()).code()).isEqualTo(3);
        assertThat(ChildJvm.run(64, "org.treps.cli.Main", "build", png.toString(), "--chain", chain.toString()).code()).isEqualTo(3);
    }

    private static long usedHeap() {
        Runtime rt = Runtime.getRuntime();
        return rt.totalMemory() - rt.freeMemory();
    }

    /** A page cut short after its header: plain info reads headers only and passes, --check decodes it and refuses it. */
    @Test void info_check_refuses_a_truncated_atlas_page() throws IOException {
        Path folder = TestPaintings.smallFolder(dir, "cut");
        Path page = folder.resolve("strokes-0.png");
        byte[] whole = Files.readAllBytes(page);
        Files.write(page, java.util.Arrays.copyOf(whole, whole.length * 6 / 10));
        assertThat(Cli.run("info", folder.toString()).code()).isZero();
        refusedInOneLine(Cli.run("info", "--check", folder.toString()), "strokes-0.png", "truncated");
        Files.write(page, whole);
        Cli ok = Cli.run("info", "--check", folder.toString());
        assertThat(ok.code()).as(ok.toString()).isZero();
        assertThat(ok.out()).contains("check: 2 images decode in full");
    }
}
