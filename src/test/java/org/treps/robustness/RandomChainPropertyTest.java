package org.treps.robustness;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.fail;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.treps.cli.Cli;
import org.treps.compose.BuildOptions;
import org.treps.compose.Surface;
import org.treps.compose.SurfaceBuilder;
import org.treps.compose.SyntheticPaintings;
import org.treps.filters.FilterChain;
import org.treps.io.chain.ChainFiles;
import org.treps.model.BadInputException;
import org.treps.model.Painting;

/**
 * Seed monkey test 7 as a property: random filters in random order in both chains, with random in-range
 * parameters, give a (strange) surface or a chain file refused with the project's own one-line error; nothing else.
 */
class RandomChainPropertyTest {
    private static final long SEED = 7_2010L;
    private static final int CHAINS = Boolean.getBoolean("treps.test.heavy") ? 5000 : 1000;

    @TempDir Path dir;

    @Test void random_chains_build_a_finite_surface_or_are_refused_as_bad_input() throws Exception {
        Painting painting = SyntheticPaintings.generate(40, 28, 14, 16, 77);
        SplittableRandom r = new SplittableRandom(SEED);
        int built = 0, refused = 0, withOff = 0;
        for (int i = 0; i < CHAINS; i++) {
            String xml = RandomChains.xml(r);
            Path file = dir.resolve("chain-" + i + ".xml");
            Files.writeString(file, xml, StandardCharsets.UTF_8);
            FilterChain chain;
            try {
                chain = ChainFiles.read(file);
            } catch (BadInputException e) {
                assertThat(e.getMessage()).as(xml).startsWith(file.toString()).doesNotContain("\n");
                refused++;
                continue;
            }
            // what was read, switched-off filters included, is what a save writes back
            Path again = dir.resolve("again-" + i + ".xml");
            ChainFiles.write(chain, again);
            assertThat(ChainFiles.read(again)).as(xml).isEqualTo(chain);
            Surface s;
            try {
                s = SurfaceBuilder.build(painting, chain, BuildOptions.defaults().withThreads(1 + i % 2));
            } catch (BadInputException e) {
                refused++;
                continue;
            } catch (RuntimeException | Error e) {
                throw new AssertionError("chain " + i + " (seed " + SEED + ") threw " + e + "\n" + xml, e);
            }
            for (float v : s.heightMap().data()) if (!Float.isFinite(v)) fail("chain %d gave a height of %s%n%s", i, v, xml);
            float[] n = s.normalMap().data();
            for (int k = 0; k < n.length; k += 3) {
                double len = Math.sqrt(n[k] * n[k] + n[k + 1] * n[k + 1] + n[k + 2] * n[k + 2]);
                if (!(Math.abs(len - 1) < 1e-3)) fail("chain %d gave a normal of length %s%n%s", i, len, xml);
            }
            if (chain.hasDisabled()) withOff++;
            built++;
        }
        assertThat(withOff).as("some built chains had switched-off filters").isPositive();
        assertThat(built + refused).isEqualTo(CHAINS);
        assertThat(built).as("most random chains are legal and build").isGreaterThan(CHAINS / 3);
        assertThat(refused).as("some misplaced filters are refused").isPositive();
    }

    @Test void through_the_command_line_the_exit_code_is_0_or_3_never_1() throws Exception {
        Path folder = TestPaintings.smallFolder(dir, "painting");
        SplittableRandom r = new SplittableRandom(SEED + 1);
        for (int i = 0; i < 12; i++) {
            Path file = dir.resolve("cli-" + i + ".xml");
            Files.writeString(file, RandomChains.xml(r), StandardCharsets.UTF_8);
            Cli c = Cli.run("build", folder.toString(), "--chain", file.toString(), "--height", dir.resolve("h" + i + ".png").toString());
            assertThat(c.code()).as(c + Files.readString(file)).isIn(0, 3);
        }
    }
}
