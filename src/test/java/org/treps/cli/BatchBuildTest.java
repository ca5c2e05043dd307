package org.treps.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.treps.compose.SyntheticPaintings;
import org.treps.io.ImageFiles;
import org.treps.io.StrokeFileWriter;
import org.treps.model.Painting;
import org.treps.model.StrokeCursor;

/** {@code treps build P1 P2 ... --out-dir DIR} and {@code --shard I/N}, on stroke folders and images written to disk. */
class BatchBuildTest {
    @TempDir Path dir;

    private Path strokeFolder(String name, long seed) {
        Painting p = SyntheticPaintings.generate(96, 64, 60, 24, seed);
        Path folder = dir.resolve(name);
        try (StrokeFileWriter w = StrokeFileWriter.create(folder, p.width(), p.height()); StrokeCursor c = p.strokes()) {
            w.colourImage(p.colour());
            w.atlasPage(0, SyntheticPaintings.atlasPage(24, seed));
            while (c.hasNext()) w.stroke(c.next());
        }
        return folder;
    }

    private Path image(Path file, long seed) {
        ImageFiles.writePng(SyntheticPaintings.generate(80, 50, 30, 16, seed).colour(), file);
        return file;
    }

    private static Set<String> names(Path folder) throws Exception {
        try (Stream<Path> files = Files.list(folder)) {
            return new java.util.TreeSet<>(files.map(f -> f.getFileName().toString()).toList());
        }
    }

    @Test void writes_name_height_and_name_normal_and_the_same_bits_as_single_builds() throws Exception {
        Path a = strokeFolder("alpha", 1), b = strokeFolder("beta", 2), c = image(dir.resolve("gamma.png"), 3);
        Path out = dir.resolve("out");
        Cli batch = Cli.run("build", a.toString(), b.toString(), c.toString(), "--out-dir", out.toString());
        assertThat(batch.code()).as(batch.toString()).isEqualTo(Main.OK);
        assertThat(names(out)).containsExactly("alpha_height.png", "alpha_normal_gl.png", "beta_height.png", "beta_normal_gl.png",
                "gamma_height.png", "gamma_normal_gl.png");
        assertThat(batch.out()).contains("built 3 of 3 paintings");
        for (Path p : List.of(a, b, c)) {
            String name = p.getFileName().toString().replace(".png", "");
            Path h = dir.resolve("single/" + name + "_h.png"), n = dir.resolve("single/" + name + "_n.png");
            assertThat(Cli.run("build", p.toString(), "--height", h.toString(), "--normal", n.toString()).code()).isEqualTo(Main.OK);
            assertThat(Files.readAllBytes(out.resolve(name + "_height.png"))).as(name + " height").isEqualTo(Files.readAllBytes(h));
            assertThat(Files.readAllBytes(out.resolve(name + "_normal_gl.png"))).as(name + " normal").isEqualTo(Files.readAllBytes(n));
        }
        Path dx = dir.resolve("dx");
        assertThat(Cli.run("build", a.toString(), "--out-dir", dx.toString(), "--normal-y", "down").code()).isEqualTo(Main.OK);
        assertThat(names(dx)).containsExactly("alpha_height.png", "alpha_normal_dx.png");
    }

    @Test void a_folder_holding_paintings_builds_each_of_them() throws Exception {
        Path collection = dir.resolve("collection");
        Files.createDirectories(collection);
        strokeFolder("collection/one", 4);
        image(collection.resolve("two.png"), 5);
        Files.writeString(collection.resolve("notes.txt"), "not a painting");
        Files.createDirectories(collection.resolve("empty-folder"));
        Path out = dir.resolve("out");
        Cli run = Cli.run("build", collection.toString(), "--out-dir", out.toString());
        assertThat(run.code()).as(run.toString()).isEqualTo(Main.OK);
        assertThat(names(out)).containsExactly("one_height.png", "one_normal_gl.png", "two_height.png", "two_normal_gl.png");
    }

    @Test void a_bad_painting_costs_one_line_and_the_others_are_built() throws Exception {
        Path good1 = strokeFolder("good1", 6), good2 = strokeFolder("good2", 7);
        Path broken = dir.resolve("broken");
        Files.createDirectories(broken);
        Files.writeString(broken.resolve("painting.xml"), "<painting version=\"1\" width=\"10\"");
        Path missing = dir.resolve("missing.png");
        Path out = dir.resolve("out");
        Cli run = Cli.run("build", good1.toString(), broken.toString(), missing.toString(), good2.toString(), "--out-dir", out.toString());
        assertThat(run.code()).isEqualTo(Main.BAD_INPUT);
        assertThat(run.errLines()).hasSize(2);
        assertThat(run.errLines().get(0)).startsWith("treps: ").contains("painting.xml");
        assertThat(run.errLines().get(1)).startsWith("treps: ").contains("missing.png").contains("not found");
        assertThat(run.err()).doesNotContain("Exception").doesNotContain("\tat ");
        assertThat(names(out)).containsExactly("good1_height.png", "good1_normal_gl.png", "good2_height.png", "good2_normal_gl.png");
        assertThat(run.out()).contains("built 2 of 4 paintings").contains("2 failed");
    }

    @Test void two_paintings_of_one_name_do_not_overwrite_each_other() throws Exception {
        Path first = strokeFolder("x/same", 8);
        image(dir.resolve("same.png"), 9);
        Cli run = Cli.run("build", first.toString(), dir.resolve("same.png").toString(), "--out-dir", dir.resolve("out").toString());
        assertThat(run.code()).isEqualTo(Main.BAD_INPUT);
        assertThat(run.errLines()).singleElement().asString().contains("same.png").contains("same name");
    }

    @Test void shards_partition_a_list_without_overlap_or_gaps() {
        List<Integer> all = new ArrayList<>();
        for (int i = 0; i < 23; i++) all.add(i);
        for (int n = 1; n <= 7; n++) {
            Set<Integer> seen = new HashSet<>();
            int total = 0;
            for (int i = 1; i <= n; i++) {
                List<Integer> mine = BatchBuild.shard(all, i, n);
                assertThat(mine.size()).as("shard %d/%d is balanced", i, n).isBetween(all.size() / n, all.size() / n + 1);
                seen.addAll(mine);
                total += mine.size();
            }
            assertThat(total).as("no painting in two shards of %d", n).isEqualTo(all.size());
            assertThat(seen).as("every painting in some shard of %d", n).containsExactlyInAnyOrderElementsOf(all);
        }
    }

    @Test void shards_on_the_command_line_split_a_collection_between_two_runs() throws Exception {
        Path collection = dir.resolve("c");
        Files.createDirectories(collection);
        for (int i = 0; i < 3; i++) image(collection.resolve("p" + i + ".png"), 10 + i);
        Path out1 = dir.resolve("o1"), out2 = dir.resolve("o2");
        assertThat(Cli.run("build", collection.toString(), "--out-dir", out1.toString(), "--shard", "1/2").code()).isEqualTo(Main.OK);
        assertThat(Cli.run("build", collection.toString(), "--out-dir", out2.toString(), "--shard", "2/2").code()).isEqualTo(Main.OK);
        assertThat(names(out1)).containsExactly("p0_height.png", "p0_normal_gl.png", "p2_height.png", "p2_normal_gl.png");
        assertThat(names(out2)).containsExactly("p1_height.png", "p1_normal_gl.png");
    }

    @Test void usage_errors_exit_2() {
        Path a = image(dir.resolve("a.png"), 1), b = image(dir.resolve("b.png"), 2);
        assertThat(Cli.run("build", a.toString(), b.toString(), "--height", dir.resolve("h.png").toString()).code()).isEqualTo(Main.USAGE);
        assertThat(Cli.run("build", a.toString(), "--out-dir", dir.toString(), "--shard", "3/2").code()).isEqualTo(Main.USAGE);
        assertThat(Cli.run("build", a.toString(), "--out-dir", dir.toString(), "--shard", "x").code()).isEqualTo(Main.USAGE);
    }

    /**
     * {@code treps build DIR/* --out-dir DIR} run twice: the second time painting a writes a_height.png, which is the
     * painting a_height.png of the same batch, read by the other job meanwhile. Refused before the first write.
     */
    @Test void a_batch_built_into_its_own_folder_twice_with_two_jobs_writes_nothing_the_second_time() throws Exception {
        Path folder = dir.resolve("art");
        Files.createDirectories(folder);
        image(folder.resolve("a.png"), 21);
        image(folder.resolve("b.png"), 22);
        strokeFolder("art/s", 23);
        Cli first = Cli.run(withOutDir(folder));
        assertThat(first.code()).as(first.toString()).isEqualTo(Main.OK);
        java.util.Map<String, byte[]> before = tree(folder);

        Cli second = Cli.run(withOutDir(folder));
        assertThat(second.code()).as(second.toString()).isEqualTo(Main.BAD_INPUT);
        assertThat(second.errLines()).singleElement().asString().startsWith("treps: ").contains("an input of this batch").contains("a_height.png");
        assertThat(second.out()).isEmpty();
        java.util.Map<String, byte[]> after = tree(folder);
        assertThat(after.keySet()).as("no file added").isEqualTo(before.keySet());
        for (String name : before.keySet()) assertThat(after.get(name)).as(name).isEqualTo(before.get(name));
    }

    /** The shell's DIR/* with --out-dir DIR and --jobs 2. */
    private static String[] withOutDir(Path folder) throws Exception {
        List<String> args = new ArrayList<>(List.of("build"));
        for (String n : names(folder)) args.add(folder.resolve(n).toString());
        args.addAll(List.of("--out-dir", folder.toString(), "--jobs", "2"));
        return args.toArray(new String[0]);
    }

    private static java.util.Map<String, byte[]> tree(Path folder) throws Exception {
        java.util.Map<String, byte[]> m = new java.util.TreeMap<>();
        try (Stream<Path> files = Files.walk(folder)) {
            for (Path p : files.filter(Files::isRegularFile).toList()) m.put(folder.relativize(p).toString(), Files.readAllBytes(p));
        }
        return m;
    }

    /** An output that is a link to another painting of the batch is that painting: compared by file identity. */
    @Test void an_output_linked_to_another_painting_of_the_batch_is_refused() throws Exception {
        Path a = image(dir.resolve("a.png"), 24), b = image(dir.resolve("b.png"), 25);
        Path out = Files.createDirectories(dir.resolve("out"));
        Files.createSymbolicLink(out.resolve("a_height.png"), b);
        byte[] painting = Files.readAllBytes(b);
        Cli run = Cli.run("build", a.toString(), b.toString(), "--out-dir", out.toString());
        assertThat(run.code()).isEqualTo(Main.BAD_INPUT);
        assertThat(run.errLines()).singleElement().asString().contains("b.png").contains("an input of this batch");
        assertThat(Files.readAllBytes(b)).isEqualTo(painting);
        assertThat(names(out)).containsExactly("a_height.png");
    }

    /** Another shard builds the painting this shard's output would replace: the check covers the whole list. */
    @Test void a_shard_never_writes_over_a_painting_of_another_shard() throws Exception {
        Path c = dir.resolve("c");
        Files.createDirectories(c);
        image(c.resolve("p.png"), 26);
        image(c.resolve("p_height.png"), 27);
        byte[] other = Files.readAllBytes(c.resolve("p_height.png"));
        Cli run = Cli.run("build", c.toString(), "--out-dir", c.toString(), "--shard", "1/2");   // p alone; p_height is shard 2's
        assertThat(run.code()).isEqualTo(Main.BAD_INPUT);
        assertThat(Files.readAllBytes(c.resolve("p_height.png"))).isEqualTo(other);
    }

    @Test void maps_may_go_into_a_stroke_painting_folder_beside_its_own_files() throws Exception {
        Path s = strokeFolder("s", 28);
        Path img = image(dir.resolve("i.png"), 29);
        Cli run = Cli.run("build", s.toString(), img.toString(), "--out-dir", s.toString());
        assertThat(run.code()).as(run.toString()).isEqualTo(Main.OK);
        assertThat(names(s)).contains("s_height.png", "i_height.png", "strokes-0.png", "painting.xml");
    }

    @Test void ao_in_a_batch_writes_name_ao_and_the_same_bits_as_a_single_build() throws Exception {
        Path a = strokeFolder("alpha", 30), c = image(dir.resolve("gamma.png"), 31);
        Path out = dir.resolve("out");
        Cli batch = Cli.run("build", a.toString(), c.toString(), "--out-dir", out.toString(), "--ao", "--bits", "16");
        assertThat(batch.code()).as(batch.toString()).isEqualTo(Main.OK);
        assertThat(names(out)).containsExactly("alpha_ao.png", "alpha_height.png", "alpha_normal_gl.png", "gamma_ao.png", "gamma_height.png", "gamma_normal_gl.png");
        Path single = dir.resolve("single_ao.png");
        assertThat(Cli.run("build", a.toString(), "--ao", single.toString(), "--bits", "16").code()).isEqualTo(Main.OK);
        assertThat(Files.readAllBytes(out.resolve("alpha_ao.png"))).isEqualTo(Files.readAllBytes(single));
        assertThat(batch.out()).contains("alpha_ao.png");
    }

    @Test void ao_with_a_file_name_in_a_batch_is_a_one_line_usage_error() {
        Path a = image(dir.resolve("a.png"), 32), b = image(dir.resolve("b.png"), 33);
        Cli run = Cli.run("build", a.toString(), b.toString(), "--out-dir", dir.resolve("out").toString(), "--ao", dir.resolve("x.png").toString());
        assertThat(run.code()).isEqualTo(Main.USAGE);
        assertThat(run.err()).contains("--ao alone").doesNotContain("\tat ");
        assertThat(Files.exists(dir.resolve("out"))).isFalse();
    }
}
