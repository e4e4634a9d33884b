"""Minimal 16-bit grayscale PNG writer and reader (stdlib zlib only).

The texture bank is written where Pillow is not available (inside Blender), and its files must
be byte-for-byte reproducible so the manifest's content hash means something. 16 bits keep the
CET's tone rows smooth (8 bits band in the lightest rows, where closure happens).
"""

from __future__ import annotations

import struct
import zlib

import numpy as np

__all__ = ["write_png16", "write_png16_rgba", "read_png16", "to_uint16"]

_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def _chunk(kind: bytes, data: bytes) -> bytes:
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))


def to_uint16(image: np.ndarray) -> np.ndarray:
    """[0, 1] floats to 16-bit values, rounded."""
    return (np.clip(image, 0.0, 1.0) * 65535.0 + 0.5).astype(">u2")


def write_png16(path, image: np.ndarray, bottom_up: bool = True) -> None:
    """Write a float image in [0, 1] as a 16-bit grayscale PNG.

    `bottom_up` says row 0 of `image` is the bottom row (the layout of every texture here);
    PNG stores the top row first, so it is flipped on the way out.
    """
    if image.ndim != 2:
        raise ValueError(f"image must be 2D (height, width), got shape {image.shape}")
    rows = to_uint16(image[::-1] if bottom_up else image)
    height, width = rows.shape
    raw = np.zeros((height, 1 + 2 * width), dtype=np.uint8)  # filter byte 0 per row
    raw[:, 1:] = rows.view(np.uint8).reshape(height, 2 * width)
    header = struct.pack(">IIBBBBB", width, height, 16, 0, 0, 0, 0)
    data = (
        _SIGNATURE
        + _chunk(b"IHDR", header)
        + _chunk(b"IDAT", zlib.compress(raw.tobytes(), 1))
        + _chunk(b"IEND", b"")
    )
    with open(path, "wb") as handle:
        handle.write(data)


def write_png16_rgba(path, image: np.ndarray, bottom_up: bool = True) -> None:
    """Write a float (height, width, 4) image in [0, 1] as a 16-bit RGBA PNG (straight alpha:
    the four channels are independent data fields, never composited)."""
    if image.ndim != 3 or image.shape[2] != 4:
        raise ValueError(f"image must be (height, width, 4), got shape {image.shape}")
    rows = to_uint16(image[::-1] if bottom_up else image)
    height, width, _ = rows.shape
    raw = np.zeros((height, 1 + 8 * width), dtype=np.uint8)
    raw[:, 1:] = np.ascontiguousarray(rows).view(np.uint8).reshape(height, 8 * width)
    header = struct.pack(">IIBBBBB", width, height, 16, 6, 0, 0, 0)
    data = (_SIGNATURE + _chunk(b"IHDR", header) + _chunk(b"IDAT", zlib.compress(raw.tobytes(), 1))
            + _chunk(b"IEND", b""))
    with open(path, "wb") as handle:
        handle.write(data)


def read_png16(path, bottom_up: bool = True) -> np.ndarray:
    """Read a PNG written by write_png16 back to float32 in [0, 1]."""
    with open(path, "rb") as handle:
        data = handle.read()
    if not data.startswith(_SIGNATURE):
        raise ValueError(f"{path}: not a PNG file")
    pos, idat, header = len(_SIGNATURE), [], None
    while pos < len(data):
        (length,) = struct.unpack(">I", data[pos : pos + 4])
        kind = data[pos + 4 : pos + 8]
        body = data[pos + 8 : pos + 8 + length]
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat.append(body)
        pos += 12 + length
    if header is None or header[2:5] != (16, 0, 0):
        raise ValueError(f"{path}: only 16-bit grayscale PNGs written by charcoal are readable")
    width, height = header[0], header[1]
    raw = np.frombuffer(zlib.decompress(b"".join(idat)), dtype=np.uint8).reshape(height, 1 + 2 * width)
    if raw[:, 0].any():
        raise ValueError(f"{path}: PNG row filters are not supported")
    rows = raw[:, 1:].copy().view(">u2").astype(np.float32) / 65535.0
    return rows[::-1].copy() if bottom_up else rows
