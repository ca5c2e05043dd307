package org.treps.robustness;

import static org.assertj.core.api.Assertions.assertThat;

import com.code_intelligence.jazzer.junit.DictionaryFile;
import com.code_intelligence.jazzer.junit.FuzzTest;
import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.nio.file.Path;
import org.junit.jupiter.api.Tag;
import org.treps.compose.BuildOptions;
import org.treps.compose.SurfaceBuilder;
import org.treps.compose.SyntheticPaintings;
import org.treps.filters.FilterChain;
import org.treps.io.chain.ChainFiles;
import org.treps.model.BadInputException;
import org.treps.model.Painting;

/**
 * Fuzzes the chain reader. Acceptable: a chain that writes back to the same chain and builds a small painting,
 * or the project's BadInputException with a one-line message. Seed corpus:
 * src/test/resources/org/treps/robustness/ChainFileFuzzTestInputs/.
 */
@Tag("fuzz")
class ChainFileFuzzTest {
    private static final Path SOURCE = Path.of("fuzzed-chain.xml");
    private static final Painting PAINTING = SyntheticPaintings.generate(12, 8, 3, 6, 5);

    @FuzzTest(maxDuration = "60s")
    @DictionaryFile(resourcePath = "chain-file.dict")
    void chainFile(byte[] xml) throws IOException {
        FilterChain chain;
        try {
            chain = ChainFiles.read(new ByteArrayInputStream(xml), SOURCE);
        } catch (BadInputException e) {
            assertThat(e.getMessage()).isNotBlank().doesNotContain("\n").hasSizeLessThan(2000);
            return;
        }
        String written = ChainFiles.toXml(chain);
        assertThat(ChainFiles.read(new ByteArrayInputStream(written.getBytes(java.nio.charset.StandardCharsets.UTF_8)), SOURCE)).isEqualTo(chain);
        SurfaceBuilder.build(PAINTING, chain, BuildOptions.defaults().withThreads(1));
    }
}
