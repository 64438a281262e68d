#!/usr/bin/env python3
"""Top view of a crackBench segment dump as a PNG (no dependencies): picture.py DUMP OUT.png [SIZE]."""
import struct, sys, zlib

def main():
    dump, out = sys.argv[1], sys.argv[2]
    size = int(sys.argv[3]) if len(sys.argv) > 3 else 800
    segs = [tuple(float(v) for v in line.split()) for line in open(dump)]
    xs = [s[0] for s in segs] + [s[2] for s in segs]
    ys = [s[1] for s in segs] + [s[3] for s in segs]
    lo_x, hi_x, lo_y, hi_y = min(xs), max(xs), min(ys), max(ys)
    scale = (size - 20) / max(hi_x - lo_x, hi_y - lo_y)
    img = bytearray(b'\xff' * (size * size * 3))
    colours = {0: (200, 200, 200), 1: (220, 0, 0), 2: (0, 0, 255)}

    def plot(x, y, c, r=0):
        for dx in range(-r, r + 1):
            for dy in range(-r, r + 1):
                px, py = x + dx, y + dy
                if 0 <= px < size and 0 <= py < size:
                    i = (py * size + px) * 3
                    img[i:i + 3] = bytes(c)

    for kind in (0, 1, 2):
        for x1, y1, x2, y2, k in segs:
            if int(k) != kind:
                continue
            a = (10 + (x1 - lo_x) * scale, size - 10 - (y1 - lo_y) * scale)
            b = (10 + (x2 - lo_x) * scale, size - 10 - (y2 - lo_y) * scale)
            n = int(max(abs(b[0] - a[0]), abs(b[1] - a[1]))) + 1
            for s in range(n + 1):
                t = s / n
                plot(int(a[0] + t * (b[0] - a[0])), int(a[1] + t * (b[1] - a[1])), colours[kind], 1 if kind else 0)

    raw = b''.join(b'\x00' + bytes(img[y * size * 3:(y + 1) * size * 3]) for y in range(size))
    def chunk(tag, data):
        return struct.pack('>I', len(data)) + tag + data + struct.pack('>I', zlib.crc32(tag + data) & 0xffffffff)
    png = b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', size, size, 8, 2, 0, 0, 0))
    png += chunk(b'IDAT', zlib.compress(raw, 9)) + chunk(b'IEND', b'')
    open(out, 'wb').write(png)

main()
