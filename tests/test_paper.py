"""The paper texture: range near white, seamless tiling, coarseness sets the feature size."""

import numpy as np
import pytest

from charcoal.textures import paper


def autocorrelation_width(image, axis=1):
    """First lag (texels) where the mean autocorrelation along `axis` falls below 1/2."""
    centred = image - image.mean()
    spectrum = np.fft.fft(centred, axis=axis)
    acf = np.fft.ifft(spectrum * spectrum.conj(), axis=axis).real
    acf = acf.mean(axis=1 - axis)
    acf /= acf[0]
    return int(np.argmax(acf < 0.5))


@pytest.mark.parametrize("depth", [0.0, 0.1, 0.3, 1.0])
def test_range_is_near_white(depth):
    image = paper(256, 256, coarseness=2.0, depth=depth)
    assert image.dtype == np.float32
    assert image.min() >= 1.0 - depth - 1e-6 and image.max() <= 1.0 + 1e-6
    if depth:
        assert image.max() - image.min() > 0.8 * depth  # the whole range is used


@pytest.mark.parametrize("axis", [0, 1])
def test_tiles_seamlessly(axis):
    image = paper(256, 192, coarseness=1.5, seed=2)
    steps = np.abs(np.diff(image, axis=axis)).mean(axis=1 - axis)
    first, last = np.take(image, 0, axis=axis), np.take(image, -1, axis=axis)
    seam = np.abs(first - last).mean()
    assert abs(seam - steps.mean()) < 4 * steps.std()


def test_coarseness_sets_the_feature_size():
    widths = [autocorrelation_width(paper(256, 256, coarseness=c, seed=4)) for c in (1.0, 2.0, 4.0)]
    assert widths[0] < widths[1] < widths[2]
    assert widths[2] >= 3 * widths[0] - 1  # roughly proportional


def test_relief_is_embossed_along_the_light_angle():
    # Embossing is a directional derivative: lit from +u, the relief changes most along u.
    image = paper(256, 256, coarseness=3.0, light_angle=0.0)
    along_u = np.abs(np.diff(image, axis=1)).mean()
    along_v = np.abs(np.diff(image, axis=0)).mean()
    assert along_u != pytest.approx(along_v, rel=0.05)
    rotated = paper(256, 256, coarseness=3.0, light_angle=90.0)
    assert not np.allclose(image, rotated)


def test_deterministic():
    assert paper(64, 64, seed=1).tobytes() == paper(64, 64, seed=1).tobytes()
    assert paper(64, 64, seed=1).tobytes() != paper(64, 64, seed=2).tobytes()


@pytest.mark.parametrize(
    "kwargs, name",
    [({"depth": 1.5}, "depth"), ({"coarseness": 0.1}, "coarseness"), ({"coarseness": 100}, "coarseness"),
     ({"light_angle": float("inf")}, "light_angle"), ({"width": 0}, "width"), ({"seed": "x"}, "seed")],
)
def test_invalid_parameters(kwargs, name):
    with pytest.raises(ValueError, match=name):
        paper(**{"width": 256, "height": 256, **kwargs})
