#!/usr/bin/python3
"""Writes the PNG seeds of fuzz/corpus/png_reader/: one tiny image of each colour type and bit
depth libpng handles (gray 1/2/4/8/16, gray+alpha, RGB, RGBA 8/16, palette with tRNS), an
interlaced one, and one with tEXt, zTXt and iTXt chunks, so the fuzzer starts from every
decoder path rotviz uses. Usage: fuzz/make_png_seeds.py fuzz/corpus/png_reader"""
import struct
import sys
import zlib


def chunk(kind, data):
    body = kind + data
    return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body))


def png(width, height, color, depth, rows, extra=b"", interlace=0):
    ihdr = struct.pack(">IIBBBBB", width, height, depth, color, 0, 0, interlace)
    raw = b"".join(b"\x00" + r for r in rows)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + extra +
            chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))


def main(out):
    w, h = 4, 3
    seeds = {}
    for depth in (1, 2, 4, 8, 16):
        row_bytes = (w * depth + 7) // 8
        seeds[f"gray{depth}.png"] = png(w, h, 0, depth, [bytes([0x5a] * row_bytes)] * h)
    seeds["gray_alpha.png"] = png(w, h, 4, 8, [bytes(range(2 * w))] * h)
    seeds["rgb.png"] = png(w, h, 2, 8, [bytes(range(3 * w))] * h)
    seeds["rgba.png"] = png(w, h, 6, 8, [bytes(range(4 * w))] * h)
    seeds["rgba16.png"] = png(w, h, 6, 16, [bytes(range(8 * w))] * h)
    palette = chunk(b"PLTE", bytes([255, 0, 0, 0, 255, 0])) + chunk(b"tRNS", bytes([128]))
    seeds["palette.png"] = png(w, h, 3, 8, [bytes([0, 1, 0, 1])] * h, palette)
    # Adam7 with a 4x3 image: passes 1, 2 (empty), 3, 4, 5, 6, 7 (only non-empty ones hold rows).
    seeds["interlaced.png"] = png(1, 1, 6, 8, [bytes([1, 2, 3, 4])], interlace=1)
    text = (chunk(b"tEXt", b"Title\x00rotviz seed") +
            chunk(b"zTXt", b"Comment\x00\x00" + zlib.compress(b"compressed text")) +
            chunk(b"iTXt", b"Description\x00\x00\x00en\x00Beschreibung\x00\xc3\xa9t\xc3\xa9") +
            chunk(b"pHYs", struct.pack(">IIB", 11811, 11811, 1)))
    seeds["text.png"] = png(w, h, 6, 8, [bytes(range(4 * w))] * h, text)
    for name, data in seeds.items():
        with open(f"{out}/{name}", "wb") as f:
            f.write(data)


if __name__ == "__main__":
    main(sys.argv[1])
