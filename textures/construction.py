"""Construction lines: the straight lines an artist blocks each figure in with, left faint.

Before the tone goes in, a draughtsman sets each object's extent and tilt with a few long
straight lines touching it: an envelope of five to eight sides, each line drawn past the
corners where it meets the next. Most of it is later covered or rubbed out; in the light
passages and around the figure it stays, faint. Side by side with the same drawing without
them, two viewers chose the drawing with them in 14 of 16 pairs (2 undecided, none against;
session 17: "light, straight guide lines, the kind an artist sketches first to set proportions
and angles").

Built into the sheet, the lines won 16 of 16 side-by-sides; a viewer of single drawings then
called them "ruler-straight hairlines, the same width all along, cutting through the objects",
hence their strands, waver and fading on figures.

Here each line is a support line of the figure's outline on the frame (the convex hull of its
projected points, n . p = max over the points), at directions spread round the circle from an
angle of the figure's own; consecutive lines meet at the envelope's corners, and each is drawn
from corner to corner and a random share further (`overshoot`), as a chain of a few
overlapping strokes (a hand's long line, not a ruled one), in two light passes (the second
restating the line from one end and straying from it as it goes), each one to three soft strands
wide and pressed unevenly along its length, wavering a little and bowed as a long stroke of
the arm is. Figures that overlap on the frame
are blocked in as one. The lines are splatted along their length (cost grows with their
length, not with the frame), so they can be redrawn whenever the camera moves.

Pure numpy: the add-on projects each figure's points and hands them here
(charcoal_addon/engine/construction.py); the sheet lays the darkness on the tooth like the
contour's line.
"""

from __future__ import annotations

import math

import numpy as np

from . import validate

__all__ = ["hull_sample", "block_in", "check_block_in"]

HULL_DIRECTIONS = 512  # directions whose extreme points sample a mesh's convex hull
HULL_CHUNK = 16384  # points projected at a time
MIN_EXTENT = 12.0  # pixels: a figure smaller than this on the frame gets no lines
PASSES = ((0.0, 1.0), (1.1, 0.6))  # (offset away from the figure in pixels, share of its weight)
STEP = 0.5  # pixels between splats along a line
GROUPED = 0.25  # figures whose boxes on the frame share this much of the smaller one are blocked in as one
# A line is FEWEST_STRANDS to MOST_STRANDS strands wide, STRAND_SPACING apart (pixels): at 1 to 3
# one-pixel strands 0.8 apart a viewer still saw "ruler-straight hairlines" (session 17); at 2 to 4
# (0.9 apart) "hair-thin" still (session 21), hence each strand's soft profile below.
FEWEST_STRANDS, MOST_STRANDS, STRAND_SPACING = 1, 3, 1.3
# Each strand is the stick's soft edge, not a hairline: splatted across its course at these
# offsets (pixels) and shares. Drawn as 1-pixel strands a line read as "hair-thin, perfectly
# straight, pressure never changes" and a polygon "like a wireframe" (session 21).
STRAND_PROFILE = ((-0.7, 0.25), (0.0, 0.5), (0.7, 0.25))
STRAND_GAIN = 1.4  # how much darker a strand's middle is laid, for the darkness its spread takes
WAVER = 0.6  # pixels: how far a line strays from its course, slowly
# A line is laid as strokes of PIECE_LENGTH pixels or so, each running PIECE_OVERLAP pixels
# into the one before (a negative overlap: a gap), set off its course by up to PIECE_OFFSET
# pixels and turned by about PIECE_TILT radians; a stroke fades in over TOUCH_DOWN pixels and
# out over LIFT_OFF. (Turned by 0.012 and fading over 6 and 18 pixels, a viewer still saw
# "dead straight, the same width and grey from end to end, no tapering", session 19.)
PIECE_LENGTH, PIECE_OVERLAP, PIECE_OFFSET, PIECE_TILT = (60.0, 130.0), (-4.0, 16.0), 1.0, 0.025
TOUCH_DOWN, LIFT_OFF = 10.0, 35.0
RESTATED_DRIFT = 0.015  # how far the second pass strays from the first by its far end, at most (a share of the line)


def hull_sample(points, directions: int = HULL_DIRECTIONS) -> np.ndarray:
    """The points of a 3D set that are extreme along `directions` directions spread over the
    sphere: vertices of its convex hull, so from any view their outline is the set's (to within
    the spacing of the directions). A mesh of a million vertices becomes a few hundred points
    that are cheap to project each time the camera moves."""
    points = np.asarray(points, dtype=np.float64)
    if points.ndim != 2 or points.shape[1] != 3:
        raise ValueError(f"points must be an (N, 3) array, got shape {points.shape}")
    if len(points) == 0:
        return points.reshape(0, 3)
    directions = validate.number("directions", directions, 4, 65536, integer=True)
    # A Fibonacci sphere: even directions without a seed.
    k = np.arange(directions) + 0.5
    z = 1.0 - 2.0 * k / directions
    ring = np.sqrt(np.maximum(0.0, 1.0 - z * z))
    turn = math.pi * (3.0 - math.sqrt(5.0)) * k
    towards = np.stack([ring * np.cos(turn), ring * np.sin(turn), z], axis=1)
    # In chunks: a million points times 512 directions at once would be 4 GB. Directions by
    # rows, so each argmax runs along contiguous memory (down the columns it was 7 times slower).
    best, where = np.full(directions, -np.inf), np.zeros(directions, dtype=np.int64)
    for start in range(0, len(points), HULL_CHUNK):
        along = towards @ points[start:start + HULL_CHUNK].T
        index = np.argmax(along, axis=1)
        value = along[np.arange(directions), index]
        better = value > best
        best[better], where[better] = value[better], index[better] + start
    return points[np.unique(where)]


def check_block_in(width, height, seed, weight, overshoot, sides) -> tuple:
    width, height = validate.size("width", width), validate.size("height", height)
    if (not isinstance(sides, tuple) or len(sides) != 2
            or not all(isinstance(s, int) and not isinstance(s, bool) for s in sides) or not 3 <= sides[0] <= sides[1] <= 16):
        raise ValueError(f"sides must be (fewest, most) whole numbers with 3 <= fewest <= most <= 16, got {sides!r}")
    return (width, height, validate.seed(seed), validate.number("weight", weight, 0.0, 1.0),
            validate.number("overshoot", overshoot, 0.0, 2.0), sides)


def _outline(points) -> np.ndarray:
    points = np.asarray(points, dtype=np.float64)
    if points.ndim != 2 or points.shape[1] != 2:
        raise ValueError(f"each figure must be an (N, 2) array of frame pixels, got shape {points.shape}")
    return points[np.isfinite(points).all(axis=1)]


def _corner(normal_a, c_a, normal_b, c_b):
    """Where the lines n_a . p = c_a and n_b . p = c_b meet (None if nearly parallel)."""
    det = normal_a[0] * normal_b[1] - normal_a[1] * normal_b[0]
    if abs(det) < 1e-6:
        return None
    return np.array([(c_a * normal_b[1] - c_b * normal_a[1]) / det, (normal_a[0] * c_b - normal_b[0] * c_a) / det])


def _envelope(points, rng, sides) -> list:
    """The (start, end, outward normal) of each side of the figure's envelope, corner to corner."""
    count = int(rng.integers(sides[0], sides[1] + 1))
    # Spread round the circle from the figure's own angle, each a little off the even spacing.
    angles = rng.uniform(0.0, 2.0 * math.pi) + np.arange(count) * 2.0 * math.pi / count
    angles = angles + rng.normal(0.0, 0.35 * math.pi / count, count)
    normals = np.stack([np.cos(angles), np.sin(angles)], axis=1)
    support = (points @ normals.T).max(axis=0)
    segments = []
    for i in range(count):
        before, after = (i - 1) % count, (i + 1) % count
        start = _corner(normals[before], support[before], normals[i], support[i])
        end = _corner(normals[i], support[i], normals[after], support[after])
        if start is not None and end is not None:
            segments.append((start, end, normals[i]))
    return segments


def _boxes_overlap(a, b) -> bool:
    """Whether two figures' boxes on the frame overlap by GROUPED or more of the smaller one."""
    low, high = np.maximum(a[0], b[0]), np.minimum(a[1], b[1])
    shared = np.prod(np.maximum(high - low, 0.0))
    smaller = min(np.prod(a[1] - a[0]), np.prod(b[1] - b[0]))
    return smaller > 0.0 and shared >= GROUPED * smaller


def _grouped(outlines, keys) -> list:
    """(key, points) per group of figures that overlap on the frame: an artist blocks in eggs
    in a bowl, or a jar before a bottle, as one mass (each its own envelope crossed the others'
    light passages with a web of lines). A group's key is its smallest figure key."""
    boxes = [(p.min(axis=0), p.max(axis=0)) if len(p) else None for p in outlines]
    parent = list(range(len(outlines)))

    def root(i):
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    for i in range(len(outlines)):
        for j in range(i):
            if boxes[i] is not None and boxes[j] is not None and _boxes_overlap(boxes[i], boxes[j]):
                parent[root(i)] = root(j)
    groups = {}
    for i in range(len(outlines)):
        groups.setdefault(root(i), []).append(i)
    return [(min(keys[i] for i in members), np.concatenate([outlines[i] for i in members]))
            for members in groups.values()]


def _splat(image, xs, ys, values) -> None:
    """Add `values` at the sub-pixel points (xs, ys), shared bilinearly between four pixels."""
    height, width = image.shape
    x0, y0 = np.floor(xs).astype(np.int64), np.floor(ys).astype(np.int64)
    fx, fy = xs - x0, ys - y0
    for dx, dy, share in ((0, 0, (1 - fx) * (1 - fy)), (1, 0, fx * (1 - fy)), (0, 1, (1 - fx) * fy), (1, 1, fx * fy)):
        x, y = x0 + dx, y0 + dy
        inside = (x >= 0) & (x < width) & (y >= 0) & (y < height)
        np.add.at(image, (y[inside], x[inside]), (values * share)[inside])


def _clip(first, last, shape):
    """The part of the segment first..last inside the frame (a pixel's margin), and where it
    starts and ends along the whole segment (0..1); None if none of it is (Liang-Barsky)."""
    height, width = shape
    delta = last - first
    low, high = 0.0, 1.0
    for p, q in ((-delta[0], first[0] + 1.0), (delta[0], width + 1.0 - first[0]),
                 (-delta[1], first[1] + 1.0), (delta[1], height + 1.0 - first[1])):
        if abs(p) < 1e-12:
            if q < 0:
                return None
            continue
        r = q / p
        if p < 0:
            low = max(low, r)
        else:
            high = min(high, r)
    if low >= high:
        return None
    return first + delta * low, first + delta * high, low, high


def _draw(passes, start, end, outward, rng, weight, overshoot) -> None:
    """One side: corner to corner, a random share of `overshoot` past each, laid as a chain of
    overlapping strokes (`_pieces`) into each of the `passes` buffers, its strands and second
    pass away from the figure (`outward`)."""
    along = end - start
    length = float(np.hypot(*along))
    if length < 1.0:
        return
    unit = along / length
    across = np.asarray(outward, dtype=np.float64)
    first = start - unit * length * overshoot * rng.uniform(0.25, 1.0)
    last = end + unit * length * overshoot * rng.uniform(0.25, 1.0)
    whole = float(np.hypot(*(last - first)))
    bow = rng.normal(0.0, 0.01) * whole  # pixels at the middle: a long stroke of the arm
    # The second pass restates the line from one end, drifting away from the first as it goes
    # (a parallel second pass read as a ruled double line).
    drift = rng.uniform(0.3, 1.0) * RESTATED_DRIFT * whole
    from_start = bool(rng.random() < 0.5)
    for s_from, s_to in _pieces(whole, rng):
        _stroke(passes, first, last, across, (s_from, s_to), bow, rng, weight, (drift, from_start))


def _pieces(whole: float, rng) -> list:
    """Where along a line (0..1) each of its strokes starts and ends: one stroke for every
    PIECE_LENGTH pixels or so, each running on past the next one's start (or, now and then,
    stopping short of it). Drawn in one piece, a long line was "perfectly straight and the same
    width the whole way, as if drawn with a ruler or a vector tool" (a viewer, session 19): a
    hand lays a long guide line as a few shorter strokes along one course."""
    count = max(1, int(round(whole / rng.uniform(*PIECE_LENGTH))))
    cuts = (np.arange(1, count) + rng.uniform(-0.3, 0.3, count - 1)) / count  # about even, not bunched
    bounds = np.concatenate([[0.0], cuts, [1.0]])
    pieces = []
    for i in range(count):
        lead = rng.uniform(*PIECE_OVERLAP) / whole if i > 0 else 0.0  # into the stroke before
        pieces.append((max(0.0, bounds[i] - lead), bounds[i + 1]))
    return pieces


def _stroke(passes, first, last, across, piece, bow, rng, weight, restated) -> None:
    """One stroke of a line from `first` to `last`: the stretch `piece` (0..1 along the line)."""
    s_from, s_to = piece
    a, b = first + (last - first) * s_from, first + (last - first) * s_to
    clipped = _clip(a, b, passes[0].shape)
    if clipped is None:
        return
    a_on, b_on, t_from, t_to = clipped
    span = float(np.hypot(*(b_on - a_on)))
    own_length = float(np.hypot(*(b - a)))
    if span < 1.0:
        return
    # t: along this stroke (0 at its start, 1 at its end), for its part on the frame; s: along the line.
    t = np.linspace(t_from, t_to, max(2, int(span / STEP)))
    s = s_from + (s_to - s_from) * t
    whole = float(np.hypot(*(last - first)))
    # Fades in and out along the stroke (a slow wave of random phase), and lighter at both ends,
    # where the stick touches down and (over a longer stretch) lifts off, drawn either way.
    phase, waves = rng.uniform(0.0, 2.0 * math.pi), rng.uniform(0.7, 2.2) * own_length / max(whole, 1.0)
    pressure = np.clip(0.6 + 0.5 * np.sin(2.0 * math.pi * waves * t + phase), 0.1, 1.0)
    down, lift = (t, 1.0 - t) if rng.random() < 0.5 else (1.0 - t, t)
    ends = np.clip(np.minimum(down * own_length / TOUCH_DOWN, lift * own_length / LIFT_OFF), 0.0, 1.0)
    # Each stroke a little off the line's course: set down a fraction of a pixel out, and turned a
    # little (its ends apart by up to about a pixel), so the strokes of one line do not join up.
    tilt = rng.normal(0.0, PIECE_TILT) * own_length * (t - 0.5)
    set_off = rng.uniform(0.0, PIECE_OFFSET)
    # A hand's line wavers a little about its course (a slow wave of a pixel or less).
    waver = WAVER * np.sin(2.0 * math.pi * s * whole / rng.uniform(40.0, 90.0) + rng.uniform(0.0, 2.0 * math.pi))
    # Not one hairline width: the stick's edge and some of its side, each strand pressed in its
    # own places, so the line thickens and thins along its length (viewers of the first lines:
    # "ruler-straight and the same thin width all along, more like thin pencil than charcoal").
    strands = int(rng.integers(FEWEST_STRANDS, MOST_STRANDS + 1))
    drift, from_start = restated
    for index, (image, (offset, share)) in enumerate(zip(passes, PASSES)):
        value = weight * share * pressure * ends * STEP * rng.uniform(0.7, 1.0)
        away = drift * (s if from_start else 1.0 - s) if index else 0.0
        for strand in range(strands):
            shift = offset + STRAND_SPACING * strand + bow * 4.0 * s * (1.0 - s) + waver + tilt + set_off + away
            points = a[None, :] + (b - a)[None, :] * t[:, None] + across[None, :] * shift[:, None]
            own = 1.0 if strand == 0 else np.clip(0.5 + 0.8 * np.sin(2.0 * math.pi * rng.uniform(1.0, 4.0) * t
                                                                       + rng.uniform(0.0, 2.0 * math.pi)), 0.0, 1.0)
            # Each splat covers about a pixel; STEP apart, a line of weight w adds up to about w.
            for off, part in STRAND_PROFILE:
                _splat(image, points[:, 0] + across[0] * off, points[:, 1] + across[1] * off,
                       value * own * part * STRAND_GAIN)


def block_in(figures, width: int, height: int, seed: int = 0, weight: float = 0.5, overshoot: float = 0.25,
             sides: tuple = (5, 8), keys=None) -> np.ndarray:
    """The darkness (0..1, float32, (height, width), row 0 at the top of the frame) of the
    construction lines of `figures`: one (N, 2) array of frame pixels (x right, y down) per
    figure, each figure with its own envelope. `weight` is a line's darkness where it is drawn
    hardest, `overshoot` how far past a corner it runs at most (a share of its length), `sides`
    the fewest and most sides of an envelope. `keys`: a whole number per figure that picks its
    lines (its index if none), so one figure's lines stay put when others come or go. The same
    figures, keys and seed give the same lines."""
    width, height, seed, weight, overshoot, sides = check_block_in(width, height, seed, weight, overshoot, sides)
    passes = [np.zeros((height, width), dtype=np.float32) for _ in PASSES]  # (a 4096-pixel frame: 64 MB each)
    if weight == 0.0:
        return passes[0].astype(np.float32)
    figures = list(figures)
    keys = list(range(len(figures))) if keys is None else [validate.seed(key) for key in keys]
    if len(keys) != len(figures):
        raise ValueError(f"keys must give one whole number per figure: {len(keys)} for {len(figures)} figures")
    for key, points in _grouped([_outline(points) for points in figures], keys):
        if len(points) < 2 or np.ptp(points, axis=0).max() < MIN_EXTENT:
            continue
        rng = np.random.default_rng((seed, key))
        for start, end, outward in _envelope(points, rng, sides):
            _draw(passes, start, end, outward, rng, weight, overshoot)
    # Within a pass the splats add up (a line's own coverage), to `weight` at most where two of
    # its lines cross; the passes lie over each other as charcoal does, each darkening what the
    # other left, so the darkness stays below 1.
    light = np.ones((height, width), dtype=np.float32)
    for image in passes:
        light *= 1.0 - np.clip(image, 0.0, weight)
    return 1.0 - light
