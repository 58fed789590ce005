"""A minimal 8-bit PNG writer and decoder (zlib + struct): ``png_bytes`` encodes a grey, grey+alpha,
RGB or RGBA image, choosing per row the filter (none, sub, up) of the smallest absolute sum;
``png_decode`` reads any non-interlaced 8-bit PNG back, every filter type, checking each chunk's CRC,
so the checks can see the textures the models embed exactly as a loader would.
"""

import struct
import zlib

import numpy as np

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
PNG_COLOUR_TYPE = {1: 0, 2: 4, 3: 2, 4: 6}  # channels -> grey, grey+alpha, RGB, RGBA
PNG_CHANNELS = {v: k for k, v in PNG_COLOUR_TYPE.items()}


def _png_chunk(tag, data):
    return struct.pack(">I", len(data)) + tag + data + struct.pack(">I", zlib.crc32(tag + data) & 0xFFFFFFFF)


def png_bytes(pixels):
    """An 8-bit PNG of `pixels` (H x W, or H x W x 1..4 uint8). Each row gets the filter, of
    none, sub and up, with the smallest sum of absolute differences."""
    image = np.asarray(pixels)
    assert image.dtype == np.uint8, image.dtype
    if image.ndim == 2:
        image = image[:, :, None]
    height, width, channels = image.shape
    rows = image.reshape(height, width * channels).astype(np.int16)
    previous = np.vstack([np.zeros((1, width * channels), np.int16), rows[:-1]])
    left = np.hstack([np.zeros((height, channels), np.int16), rows[:, :-channels]])
    candidates = [rows, rows - left, rows - previous]  # filter types 0, 1, 2
    raw = bytearray()
    for y in range(height):
        filtered = [c[y].astype(np.uint8) for c in candidates]
        cost = [int(np.abs(f.astype(np.int8).astype(np.int32)).sum()) for f in filtered]
        kind = int(np.argmin(cost))
        raw.append(kind)
        raw += filtered[kind].tobytes()
    header = struct.pack(">IIBBBBB", width, height, 8, PNG_COLOUR_TYPE[channels], 0, 0, 0)
    return (PNG_SIGNATURE + _png_chunk(b"IHDR", header) + _png_chunk(b"IDAT", zlib.compress(bytes(raw), 9)) +
            _png_chunk(b"IEND", b""))


def png_decode(data):
    """Decodes an 8-bit, non-interlaced PNG (any filter) to an H x W x C uint8 array; checks the CRCs."""
    if data[:8] != PNG_SIGNATURE:
        raise ValueError("not a PNG (bad signature)")
    pos, header, idat = 8, None, bytearray()
    while True:
        if pos + 8 > len(data):
            raise ValueError("PNG ends without IEND")
        (length,) = struct.unpack(">I", data[pos:pos + 4])
        tag = data[pos + 4:pos + 8]
        body = data[pos + 8:pos + 8 + length]
        (crc,) = struct.unpack(">I", data[pos + 8 + length:pos + 12 + length])
        if zlib.crc32(tag + body) & 0xFFFFFFFF != crc:
            raise ValueError(f"PNG chunk {tag!r} has a bad CRC")
        pos += 12 + length
        if tag == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif tag == b"IDAT":
            idat += body
        elif tag == b"IEND":
            break
    width, height, depth, colour_type, _, _, interlace = header
    if depth != 8 or interlace != 0 or colour_type not in PNG_CHANNELS:
        raise ValueError(f"unsupported PNG: depth {depth}, colour type {colour_type}, interlace {interlace}")
    channels = PNG_CHANNELS[colour_type]
    stride = width * channels
    raw = np.frombuffer(zlib.decompress(bytes(idat)), np.uint8)
    if raw.size != height * (stride + 1):
        raise ValueError("PNG image data has the wrong size")
    raw = raw.reshape(height, stride + 1)
    out = np.zeros((height, stride), np.uint8)
    prior = np.zeros(stride, np.int32)
    for y in range(height):
        kind, line = raw[y, 0], raw[y, 1:].astype(np.int32)
        if kind == 0:
            row = line
        elif kind == 1:
            row = np.cumsum(line.reshape(width, channels), axis=0).reshape(-1) & 0xFF
        elif kind == 2:
            row = (line + prior) & 0xFF
        elif kind in (3, 4):
            row = np.zeros(stride, np.int32)
            for x in range(stride):
                a = row[x - channels] if x >= channels else 0
                b = prior[x]
                c = prior[x - channels] if x >= channels else 0
                if kind == 3:
                    predictor = (a + b) // 2
                else:
                    p = a + b - c
                    pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                    predictor = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
                row[x] = (line[x] + predictor) & 0xFF
        else:
            raise ValueError(f"PNG row {y} has filter type {kind}")
        out[y] = row
        prior = row.astype(np.int32)
    return out.reshape(height, width, channels)
