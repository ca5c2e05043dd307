package org.treps.rti;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

/** Reads a JPEG's frame header (SOF0..SOF2) by hand: each component's sampling byte, 0x11 meaning no subsampling. */
final class JpegSampling {
    private JpegSampling() {}

    static List<Integer> factors(Path jpeg) throws IOException {
        byte[] d = Files.readAllBytes(jpeg);
        if ((d[0] & 0xff) != 0xff || (d[1] & 0xff) != 0xd8) throw new IOException(jpeg + " is not a JPEG");
        int p = 2;
        while (p + 4 < d.length) {
            if ((d[p] & 0xff) != 0xff) throw new IOException("lost marker sync at " + p);
            int marker = d[p + 1] & 0xff, length = (d[p + 2] & 0xff) << 8 | d[p + 3] & 0xff;
            if (marker >= 0xc0 && marker <= 0xc2) {
                int components = d[p + 9] & 0xff;
                List<Integer> out = new ArrayList<>();
                for (int c = 0; c < components; c++) out.add(d[p + 10 + 3 * c + 1] & 0xff);
                return out;
            }
            p += 2 + length;
        }
        throw new IOException("no frame header in " + jpeg);
    }
}
