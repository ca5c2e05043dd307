package org.treps.io;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.treps.model.BadInputException;
import org.treps.model.Painting;
import org.treps.model.RgbaImage;

class InputFilesTest {
    @TempDir Path dir;

    @Test void a_stroke_painting_lists_its_folder_xml_colour_image_and_every_atlas_page() {
        Path folder = dir.resolve("p");
        try (StrokeFileWriter w = StrokeFileWriter.create(folder, 8, 6)) {
            w.colourImage(new RgbaImage(8, 6));
            w.atlasPage(0, new RgbaImage(16, 16));
            w.atlasPage(3, new RgbaImage(16, 16));
        }
        Painting p = PaintingFiles.open(folder);
        assertThat(p.files()).extracting(f -> folder.relativize(f.toAbsolutePath().normalize()).toString())
                .containsExactlyInAnyOrder("", "painting.xml", "painting.png", "strokes-0.png", "strokes-3.png");
        InputFiles in = InputFiles.of(p);
        for (String name : new String[] {"painting.png", "strokes-3.png", "painting.xml"})
            assertThatThrownBy(() -> in.refuse(folder.resolve(name))).isInstanceOf(BadInputException.class)
                    .hasMessageContaining("refusing to overwrite").hasMessageContaining(name);
        in.refuse(folder.resolve("strokes-3_height.png"));
    }

    @Test void links_and_dot_dot_paths_to_an_input_are_the_input() throws IOException {
        Path input = Files.writeString(dir.resolve("in.png"), "x");
        Path sym = Files.createSymbolicLink(dir.resolve("sym.png"), input);
        Path hard = Files.createLink(dir.resolve("hard.png"), input);
        Files.createDirectories(dir.resolve("sub"));
        Path folderLink = Files.createSymbolicLink(dir.resolve("again"), dir);
        InputFiles in = InputFiles.of((Path) null, input);
        for (Path target : new Path[] {sym, hard, dir.resolve("sub/../in.png"), folderLink.resolve("in.png"), input})
            assertThatThrownBy(() -> in.refuse(target)).as(target.toString()).hasMessageContaining("is the input " + input);
        in.refuse(dir.resolve("new.png"));
        assertThat(InputFiles.of(dir.resolve("new.png")).files()).hasSize(1);
        assertThat(InputFiles.NONE.and((Path) null).files()).isEmpty();
    }
}
