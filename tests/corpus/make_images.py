#!/usr/bin/env python3
"""Writes the malformed image files of images/ (the bad-image corpus
of docs/images.md, "Tests").
Each is broken in one way; images.txt says what RayLab must report."""
import os
import struct
import zlib

HERE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "images")


def chunk(kind, data):
    b = struct.pack(">4sI", kind, len(data)) + data
    return b + (b"\0" if len(data) % 2 else b"")


def form(*chunks):
    body = b"".join(chunks)
    return b"FORM" + struct.pack(">I", 4 + len(body)) + b"ILBM" + body


def bmhd(w, h, planes, masking=0, compression=1):
    return chunk(b"BMHD", struct.pack(">HHhhBBBBHBBHH", w, h, 0, 0, planes, masking, compression, 0, 0, 1, 1, w, h))


def tga(idlen=0, cmtype=0, itype=2, w=4, h=4, bpp=24, desc=0, cmlen=0, cmbits=0):
    return struct.pack("<BBBHHBHHHHBB", idlen, cmtype, itype, 0, cmlen, cmbits, 0, 0, w, h, bpp, desc)


def png_chunk(kind, data, crc=None):
    if crc is None:
        crc = zlib.crc32(kind + data)
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", crc & 0xFFFFFFFF)


def png(w, h, idat, extra=b"", depth=8, ctype=2):
    ihdr = struct.pack(">IIBBBBB", w, h, depth, ctype, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + png_chunk(b"IHDR", ihdr) + extra + png_chunk(b"IDAT", idat) +
            png_chunk(b"IEND", b""))


# a 4x4 RGB picture's rows, each with filter byte 0
PNG_ROWS = zlib.compress(b"".join(b"\0" + bytes(range(12)) for _ in range(4)))


FILES = {
    # IFF ILBM
    "empty.iff": b"",
    "garbage.iff": bytes(range(256)) * 4,
    "not-ilbm.iff": b"FORM" + struct.pack(">I", 12) + b"8SVX" + b"\0" * 8,
    "truncated-header.iff": b"FORM\x00\x00",
    "no-bmhd.iff": form(chunk(b"BODY", b"")),
    "no-body.iff": form(bmhd(4, 4, 24)),
    "huge-65535.iff": form(bmhd(65535, 65535, 24), chunk(b"BODY", b"")),
    "form-size-too-big.iff": b"FORM" + struct.pack(">I", 10**9) + b"ILBM" + bmhd(4, 4, 24) + chunk(b"BODY", b"\0" * 10),
    "zero-planes.iff": form(bmhd(4, 4, 0), chunk(b"BODY", b"")),
    "nine-planes.iff": form(bmhd(4, 4, 9, 0, 0), chunk(b"BODY", b"\0" * 72)),
    "zero-width.iff": form(bmhd(0, 4, 24), chunk(b"BODY", b"")),
    "bad-compression.iff": form(bmhd(4, 1, 24, 0, 7), chunk(b"BODY", b"\0" * 48)),
    # a repeat run of 100 bytes where a plane row holds 2
    "byterun-past-row.iff": form(bmhd(16, 1, 24), chunk(b"BODY", bytes([256 - 99, 0x55]) * 24)),
    "body-too-short.iff": form(bmhd(16, 8, 24, 0, 0), chunk(b"BODY", b"\0" * 20)),
    "colormapped-no-cmap.iff": form(bmhd(16, 1, 2, 0, 0), chunk(b"BODY", b"\0" * 4)),
    "index-beyond-cmap.iff": form(bmhd(16, 1, 2, 0, 0), chunk(b"CMAP", b"\0\0\0\xff\xff\xff"),
                                  chunk(b"BODY", b"\xff\xff\xff\xff")),
    "ham.iff": form(bmhd(16, 1, 6, 0, 0), chunk(b"CAMG", struct.pack(">I", 0x800)), chunk(b"CMAP", b"\0" * 48),
                    chunk(b"BODY", b"\0" * 12)),
    "ehb.iff": form(bmhd(16, 1, 6, 0, 0), chunk(b"CAMG", struct.pack(">I", 0x80)), chunk(b"CMAP", b"\0" * 96),
                    chunk(b"BODY", b"\0" * 12)),
    "chunk-past-end.iff": b"FORM" + struct.pack(">I", 32) + b"ILBM" + b"BMHD" + struct.pack(">I", 1000) + b"\0" * 12,
    # TGA
    "empty.tga": b"",
    "truncated.tga": tga() + b"\0" * 20,
    "huge-65535.tga": tga(w=65535, h=65535),
    # 12 of the 16 pixels
    "rle-truncated.tga": tga(itype=10) + b"\x83\0\0\0" * 3,
    "huge-rle-65535.tga": tga(itype=10, w=65535, h=65535) + b"\xff\0\0\0",
    "colormap-0-bit.tga": tga(cmtype=1, itype=1, bpp=8) + b"\0" * 64,
    "colormap-none.tga": tga(cmtype=0, itype=1, bpp=8) + b"\0" * 16,
    "colormap-index.tga": tga(cmtype=1, itype=1, bpp=8, w=2, h=1, cmlen=2, cmbits=24) + b"\0" * 6 + b"\0\5",
    "colormap-truncated.tga": tga(cmtype=1, itype=1, bpp=8, cmlen=200, cmbits=24) + b"\0" * 12,
    "rle-16-bit-indices.tga": tga(cmtype=1, itype=9, bpp=16, cmlen=2, cmbits=24) + b"\0" * 6 + b"\x8f\0\0",
    "grey-24-bit.tga": tga(itype=3, bpp=24) + b"\0" * 48,
    "12-bit.tga": tga(bpp=12) + b"\0" * 32,
    "zero-size.tga": tga(w=0, h=0),
    "short-header.tga": tga()[:10],
    # PPM
    "empty.ppm": b"",
    "p3-letters.ppm": b"P3\n2 2\n255\n0 0 0 0 0 x 0 0 0 0 0 0\n",
    "p1-digit.ppm": b"P1\n2 1\n0 2\n",
    "p2-short.ppm": b"P2\n2 2\n255\n1 2 3      ",
    "p4-truncated.ppm": b"P4\n10 2\n\x01\x02\x03",
    "p5-maxval-zero.ppm": b"P5 1 1 0\n\x01",
    "huge-p1-65535.ppm": b"P1 65535 65535\n0",
    "truncated.ppm": b"P6\n4 4\n255\n" + b"\0" * 20,
    "huge-65535.ppm": b"P6\n65535 65535\n255\n",
    "maxval-zero.ppm": b"P6\n1 1\n0\n\0\0\0",
    "maxval-too-big.ppm": b"P6\n1 1\n70000\n" + b"\0" * 6,
    "negative-size.ppm": b"P6\n-4 4\n255\n" + b"\0" * 48,
    "no-maxval.ppm": b"P6\n4 4\n",
    "bad-magic.ppm": b"P7\n4 4\n255\n" + b"\0" * 48,
    "huge-number.ppm": b"P6\n99999999999999999999 1\n255\n\0\0\0",
    "garbage.ppm": b"P6\n\xff\xfe\xfd",
    # PNG (tested only when RayLab was built with libpng)
    "png-huge-ihdr.png": png(65535, 65535, PNG_ROWS),
    "png-idat-cut.png": png(4, 4, PNG_ROWS[:-9]),
    "png-chunk-past-end.png": png(4, 4, PNG_ROWS, struct.pack(">I", 788000000) + b"tEXt" + b"x" * 20),
    "png-bad-checksum.png": png(4, 4, PNG_ROWS)[:-24] + b"\0\0\0\0" + png(4, 4, PNG_ROWS)[-20:],
    "png-depth-3.png": png(4, 4, PNG_ROWS, depth=3),
}


def main():
    os.makedirs(HERE, exist_ok=True)
    for name, data in FILES.items():
        with open(os.path.join(HERE, name), "wb") as f:
            f.write(data)
    print("%d files in %s" % (len(FILES), HERE))


if __name__ == "__main__":
    main()
