package org.treps.io;

import java.io.FilterInputStream;
import java.io.IOException;
import java.io.InputStream;
import org.treps.model.Progress;

/** Reports bytes read out of a known total, at most once per 256 KB, so a long pass can show a bar. */
final class ProgressInputStream extends FilterInputStream {
    private static final long STEP = 256 * 1024;
    private final Progress progress;
    private final long total;
    private long done;
    private long reported;

    ProgressInputStream(InputStream in, long total, Progress progress) {
        super(in);
        this.total = total;
        this.progress = progress;
    }

    @Override public int read() throws IOException {
        int b = super.read();
        if (b >= 0) advance(1);
        return b;
    }

    @Override public int read(byte[] buf, int off, int len) throws IOException {
        int n = super.read(buf, off, len);
        if (n > 0) advance(n);
        return n;
    }

    @Override public long skip(long n) throws IOException {
        long skipped = super.skip(n);
        advance(skipped);
        return skipped;
    }

    private void advance(long n) {
        done += n;
        if (done - reported >= STEP || done >= total) {
            reported = done;
            progress.update(Math.min(done, total), total);
        }
    }
}
