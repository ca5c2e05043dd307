package org.treps.io;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.junit.jupiter.params.provider.ValueSource;
import org.treps.model.BadInputException;
import org.treps.model.Painting;

/** Every refusal of the reader, each driven by a small malformed file under src/test/resources/strokefiles/. */
class StrokeFileValidationTest {
    @TempDir Path dir;

    @ParameterizedTest(name = "{0}")
    @CsvSource(delimiter = '|', textBlock = """
            malformed-unclosed-tag.xml        | 6  | malformed XML: The element type "stroke" must be terminated
            malformed-truncated.xml           | 6  | malformed XML: XML document structures must start and end within the same entity
            atlas-undeclared.xml              | 6  | stroke 1: atlas 5 is not declared by any <atlas> element
            atlas-file-missing.xml            | 5  | atlas 1: file strokes-9.png not found
            atlas-file-not-an-image.xml       | 4  | garbage.png: not an image in a format TRePS reads
            atlas-page-huge-header.xml        | 4  | atlas 0: page huge.png size 100000x100000 exceeds the largest side
            colour-signed.xml                 | 5  | stroke 4: 'colour' is '#+12345', not a colour written #RRGGBB
            malformed-text-after-root.xml     | 5  | malformed XML
            atlas-declared-twice.xml          | 5  | atlas 0: declared twice
            rectangle-outside-page.xml        | 6  | stroke 1: atlas rectangle 60,0 10x8 lies outside atlas page 0 (64x64)
            rectangle-outside-late-page.xml   | 6  | stroke 1: atlas rectangle reaches y=18, outside atlas page 1 (32x16)
            duplicate-id.xml                  | 7  | stroke 7: duplicate id
            duplicate-large-id.xml            | 7  | stroke 2000000000: duplicate id
            size-zero.xml                     | 5  | stroke 3: size 0x8 is not positive
            size-negative.xml                 | 5  | stroke 3: size 4x-3 is not positive
            source-negative.xml               | 5  | stroke 3: 'sx' is -1, it must lie in 0..
            image-missing.xml                 | 3  | painting image: file nothere.png not found
            image-size-mismatch.xml           | 3  | painting image painting.png is 8x6 but the painting is 10x6
            painting-size-absent.xml          | 3  | <painting> has no 'width' attribute
            painting-size-huge.xml            | 3  | painting size 100000x100000 exceeds the largest side
            painting-size-zero.xml            | 3  | painting size 8x0 is not positive
            name-parent-escape.xml            | 3  | painting image: file name '../outside.png' climbs out of the painting folder
            name-nested-parent-escape.xml     | 4  | atlas 0: file name 'sub/../../outside.png' climbs out of the painting folder
            name-absolute.xml                 | 4  | atlas 0: file name '/etc/passwd' is absolute
            name-backslash.xml                | 4  | atlas 0: file name '..\\outside.png' is absolute or uses backslashes
            xxe-external-entity.xml           | 3  | a DOCTYPE is not allowed in a stroke file
            xxe-external-dtd.xml              | 3  | a DOCTYPE is not allowed in a stroke file
            billion-laughs.xml                | 14 | a DOCTYPE is not allowed in a stroke file
            version-unknown.xml               | 3  | stroke-file version '2' is not supported
            version-absent.xml                | 3  | <painting> has no 'version' attribute
            wrong-root.xml                    | 3  | the root element is <svg>, expected <painting>
            id-out-of-range.xml               | 5  | stroke: 'id' is 4294967296, outside the integer range
            id-negative.xml                   | 5  | stroke: 'id' is -1, it must lie in 0..2147483647
            value-not-numeric.xml             | 5  | stroke 4: 'x' is '12px', not an integer
            attribute-missing.xml             | 5  | stroke 4: <stroke> has no 'y' attribute
            smooth-without-colour.xml         | 5  | stroke 4: a stroke with <point>s needs 'colour' and 'size' attributes
            colour-malformed.xml              | 5  | stroke 4: 'colour' is 'red', not a colour written #RRGGBB
            pressure-out-of-range.xml         | 7  | stroke 4, point 2: 'pressure' is 1.5, it must lie in 0..1
            point-not-finite.xml              | 6  | stroke 4, point 1: 'x' is 'Infinity', not a finite number
            layer-out-of-range.xml            | 5  | stroke 4: 'layer' is 70000, it must lie in 0..65535
            """)
    void refusesWithFileLineAndProblem(String fixture, int line, String problem) {
        Path folder = StrokeFixtures.folderFor(fixture, dir);
        Path xml = folder.resolve("painting.xml");

        assertThatThrownBy(() -> PaintingFiles.open(folder))
                .isInstanceOfSatisfying(BadInputException.class, e -> {
                    assertThat(e.file()).isEqualTo(xml);
                    assertThat(e.line()).isEqualTo(line);
                    assertThat(e.getMessage()).startsWith(xml + ":" + line + ": ").contains(problem).doesNotContain("\n");
                });
    }

    @ParameterizedTest
    @ValueSource(strings = {"xxe-external-entity.xml", "billion-laughs.xml"})
    void entitiesAreNeverExpanded(String fixture) {
        Path folder = StrokeFixtures.folderFor(fixture, dir);
        assertThatThrownBy(() -> PaintingFiles.open(folder))
                .isInstanceOf(BadInputException.class)
                .message().doesNotContain("root:").doesNotContain("haha").hasSizeLessThan(300);
    }

    @Test void theBaselineFixtureReads() {
        Painting p = PaintingFiles.open(StrokeFixtures.folderFor("valid.xml", dir));
        assertThat(p.strokeCount()).isEqualTo(2);
        assertThat(p.stats().smoothStrokes()).isEqualTo(1);
        assertThat(p.stats().atlasPages()).isEqualTo(2);
        assertThat(StrokeFileRoundTripTest.readAll(p)).hasSize(2);
    }

    @Test void aStrokeFileWithNoStrokesIsAFlatPainting() {
        Painting p = PaintingFiles.open(StrokeFixtures.folderFor("no-strokes.xml", dir));
        assertThat(p.hasStrokes()).isFalse();
        assertThat(p.colour().width()).isEqualTo(8);
        assertThat(StrokeFileRoundTripTest.readAll(p)).isEmpty();
    }

    @Test void unknownAttributesAndElementsAreIgnored() {
        Painting p = PaintingFiles.open(StrokeFixtures.folderFor("unknown-attributes-and-elements.xml", dir));
        assertThat(StrokeFileRoundTripTest.readAll(p)).singleElement()
                .satisfies(s -> assertThat(s.image().width()).isEqualTo(10));
    }

    @Test void aSymbolicLinkOutOfTheFolderIsRefused() throws Exception {
        Path folder = StrokeFixtures.folderFor("symlink-escape.xml", dir);
        Files.createSymbolicLink(folder.resolve("link.png"), dir.resolve("outside.png"));
        assertThatThrownBy(() -> PaintingFiles.open(folder))
                .isInstanceOf(BadInputException.class)
                .hasMessageContaining("painting.xml:4: atlas 0: file name 'link.png' is a link to")
                .hasMessageContaining("outside the painting folder");
    }

    @Test void aSymbolicLinkInsideTheFolderIsFine() throws Exception {
        Path folder = StrokeFixtures.folderFor("symlink-escape.xml", dir);
        Files.createSymbolicLink(folder.resolve("link.png"), folder.resolve("strokes-0.png"));
        assertThat(PaintingFiles.open(folder).stats().atlasPages()).isEqualTo(1);
    }

    @Test void aFolderWithoutPaintingXmlIsRefused() throws Exception {
        Path empty = Files.createDirectories(dir.resolve("empty"));
        assertThatThrownBy(() -> PaintingFiles.open(empty)).isInstanceOf(BadInputException.class)
                .hasMessage(empty + ": is a folder without painting.xml, so not a stroke painting");
    }
}
