"""Checks that a PNG or SVG drawn by hic-sim plot is a real figure, not a blank canvas.

png FILE MIN_COLOURS MIN_INK: decodes the PNG (zlib + numpy: 8-bit RGB/RGBA/grey,
  non-interlaced, the five PNG filters) and prints the number of distinct colours, the
  fraction of non-white pixels and the number of pixels in the first series' colour; fails
  below the minima (or below 200 pixels of the first series: axes and text alone do not pass).
svg FILE: parses the XML and prints the number of points of the longest <path>.
"""
import sys
import xml.etree.ElementTree as ET
import re
import struct
import zlib

import numpy as np


def decode_png(path):
    data = open(path, "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
    pos, idat, header = 8, b"", None
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    width, height, depth, colour, _, _, interlace = header
    assert depth == 8 and interlace == 0, header
    channels = {0: 1, 2: 3, 4: 2, 6: 4}[colour]
    raw = zlib.decompress(idat)
    stride = width * channels
    img = np.zeros((height, stride), dtype=np.int32)
    prev = np.zeros(stride, dtype=np.int32)
    for y in range(height):
        f = raw[y * (stride + 1)]
        line = np.frombuffer(raw, np.uint8, stride, y * (stride + 1) + 1).astype(np.int32)
        out = np.zeros(stride, dtype=np.int32)
        for x in range(stride):
            a = out[x - channels] if x >= channels else 0
            b = prev[x]
            c = prev[x - channels] if x >= channels else 0
            if f == 0:
                p = 0
            elif f == 1:
                p = a
            elif f == 2:
                p = b
            elif f == 3:
                p = (a + b) // 2
            else:
                pa, pb, pc = abs(b - c), abs(a - c), abs(a + b - 2 * c)
                p = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
            out[x] = (line[x] + p) & 255
        img[y] = out
        prev = out
    return img.reshape(height, width, channels)


def main():
    kind, path = sys.argv[1], sys.argv[2]
    if kind == "png":
        img = decode_png(path)[:, :, :3]
        colours = len(np.unique(img.reshape(-1, img.shape[2]), axis=0))
        ink = float(np.mean(np.any(img < 250, axis=2)))
        # the first data series is drawn in blue (#0072B2, analysis/plot.cpp; Fig. 11's
        # wrist too): the data line itself
        first = int(np.sum((img[:, :, 0] < 60) & (img[:, :, 1] > 80) & (img[:, :, 1] < 150)
                           & (img[:, :, 2] > 140)))
        print(colours, ink, first)
        if colours < int(sys.argv[3]) or ink < float(sys.argv[4]) or first < 200:
            sys.exit("blank-looking PNG: %d colours, %.4f ink, %d pixels of the first series"
                     % (colours, ink, first))
    else:
        root = ET.parse(path).getroot()
        assert root.tag.endswith("svg"), root.tag
        longest = 0
        for el in root.iter():
            if el.tag.endswith("path"):
                longest = max(longest, len(re.findall(r"[ML]", el.get("d", ""))))
        print(longest)


main()
