package org.treps.track;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.treps.cli.Main;

/** Several cameras recorded in step: a folder each, the same timestamps, replayable together. */
class RecordInStepTest {
    @TempDir Path tmp;

    @Test void twoSourcesGiveFoldersThatReplayTogether() throws Exception {
        MulticamReplay r = new MulticamReplay();
        List<FrameSource> sources = List.of(new ImageSequenceSource(r.folder.resolve("cam0"), 30, false),
                new ImageSequenceSource(r.folder.resolve("cam2"), 30, false));
        List<FrameRecorder> recorders = List.of(new FrameRecorder(tmp.resolve("s/cam0")), new FrameRecorder(tmp.resolve("s/cam1")));
        double spread;
        try {
            spread = TrackingRun.recordInStep(sources, recorders, 0.5, n -> {});
        } finally {
            for (FrameRecorder rec : recorders) rec.close();
            for (FrameSource s : sources) s.close();
        }
        assertThat(spread).isZero();   // replays' clocks agree exactly
        assertThat(recorders.get(0).frameCount()).isEqualTo(16).isEqualTo(recorders.get(1).frameCount());
        assertThat(Files.readString(tmp.resolve("s/cam0/timestamps.csv"))).isEqualTo(Files.readString(tmp.resolve("s/cam1/timestamps.csv")));
        List<FrameSource> again = ReplaySet.open(List.of(tmp.resolve("s/cam0"), tmp.resolve("s/cam1")), 30);
        again.forEach(FrameSource::close);
    }

    @Test void missingCamerasLeaveNothingBehind() {
        PrintStream oldErr = System.err;
        ByteArrayOutputStream buffer = new ByteArrayOutputStream();
        System.setErr(new PrintStream(buffer, true, StandardCharsets.UTF_8));
        int code;
        try {
            code = Main.run("record", "--camera", "37", "--camera", "38", "--out", tmp.resolve("rec").toString(), "--seconds", "1");
        } finally {
            System.setErr(oldErr);
        }
        String err = buffer.toString(StandardCharsets.UTF_8).lines().filter(l -> !l.contains("WARN")).reduce("", (a, b) -> a + b + "\n");
        assertThat(code).isEqualTo(3);
        assertThat(err.strip()).doesNotContain("\n").contains("37");
        assertThat(tmp.resolve("rec")).doesNotExist();
    }
}
