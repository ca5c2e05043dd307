package org.treps.track;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.condition.EnabledIfSystemProperty;
import org.opencv.core.Mat;
import org.treps.model.CameraSettings;

/**
 * Measuring aid, not a check: every face the default detector reports in each replay, per frame (box, score, whether
 * the picker chose it), with the frame's truth, to target/face-tracks/NAME.csv, for studying how still boxes jitter
 * and how visitors move. Run with -Dtreps.dump=true.
 */
@EnabledIfSystemProperty(named = "treps.dump", matches = "true")
class FaceTrackDump {
    private static final String[] REPLAYS = {"busy_walk", "busy_still", "busy_leave_return", "busy_portrait", "busy_small_owner",
            "walk_across", "approach", "crowd", "leave_return", "handover"};

    @Test
    void dumpEveryReplay() throws IOException {
        Path out = Path.of("target/face-tracks");
        Files.createDirectories(out);
        CameraSettings s = CameraSettings.defaults().withMirror(false);
        for (String name : REPLAYS) {
            Replay r = new Replay(name);
            StringBuilder sb = new StringBuilder("frame,t,present,eye_x,eye_y,face_w,x,y,w,h,score,picked\n");
            try (ImageSequenceSource source = new ImageSequenceSource(r.folder, r.fps, false);
                 FaceDetector detector = FrameProcessor.createDetector(s)) {
                FacePicker picker = new FacePicker();
                for (Frame next = source.next(); next != null; next = source.next()) {
                    try (Frame f = next) {
                        Mat colour = FrameProcessor.colourOf(f, false);
                        Mat gray = FrameProcessor.prepare(colour, s.threshold());
                        List<FaceCandidate> faces = detector.detect(colour, gray);
                        FaceCandidate picked = picker.pick(faces, f.seconds());
                        detector.owner(picker.owner());
                        Replay.Truth t = r.truth.get(f.index());
                        String head = String.format(Locale.ROOT, "%d,%.4f,%d,%.2f,%.2f,%.2f", t.frame(), t.seconds(), t.present() ? 1 : 0,
                                t.eye().x(), t.eye().y(), t.faceWidth());
                        if (faces.isEmpty()) sb.append(head).append(",,,,,,\n");
                        for (FaceCandidate c : faces)
                            sb.append(head).append(String.format(Locale.ROOT, ",%.2f,%.2f,%.2f,%.2f,%.3f,%d%n", c.box().x(), c.box().y(),
                                    c.box().width(), c.box().height(), c.confidence(), c == picked ? 1 : 0));
                        colour.release();
                        gray.release();
                    }
                }
            }
            Files.writeString(out.resolve(name + ".csv"), sb.toString());
        }
    }
}
