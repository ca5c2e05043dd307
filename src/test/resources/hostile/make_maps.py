"""Writes the binary hostile image fixtures (run once; the files are committed). See README.md."""
import io, random, struct, zlib
from PIL import Image

def chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)

def header_only(w, h):
    ihdr = struct.pack(">IIBBBBB", w, h, 8, 6, 0, 0, 0)
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + chunk(b"IDAT", zlib.compress(b"\x00")) + chunk(b"IEND", b"")

random.seed(2010)
flat = Image.new("RGB", (96, 64), (128, 128, 255))
noisy = Image.new("RGB", (96, 64))
noisy.putdata([(random.randrange(120, 137), random.randrange(120, 137), 255) for _ in range(96 * 64)])
buf = io.BytesIO(); noisy.save(buf, "PNG"); whole = buf.getvalue()
open("map-truncated.png", "wb").write(whole[: len(whole) * 6 // 10])
open("map-header-100000x100000.png", "wb").write(header_only(100000, 100000))
open("map-header-20000x20000.png", "wb").write(header_only(20000, 20000))
open("map-zero-byte.png", "wb").write(b"")
buf = io.BytesIO(); flat.save(buf, "JPEG", quality=95); open("map-jpeg-named.png", "wb").write(buf.getvalue())
open("map-text-named.png", "wb").write(b"this is a note, not a normal map\n")
open("map-signature-only.png", "wb").write(b"\x89PNG\r\n\x1a\n")
