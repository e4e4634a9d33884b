"""The contrast enhanced texture: tone order, density, operator, seams, determinism."""

import numpy as np
import pytest

from charcoal.textures import Gamma, PiecewiseLinear, Step, cet
from charcoal.textures.cet import grain_offsets

SIZE = 256


def band_means(image, bands=16):
    """Mean brightness of `bands` horizontal bands, from v = 0 (row 0) upwards."""
    return image.reshape(bands, -1, image.shape[1]).mean(axis=(1, 2))


def test_shape_dtype_and_range():
    image = cet(Gamma(2.5), 1.0, width=128, height=64)
    assert image.shape == (64, 128) and image.dtype == np.float32
    assert image.min() >= 0.0 and image.max() <= 1.0


def test_grain_count_follows_density():
    # Without blur, each black texel is at least one grain; at low density few grains collide.
    image = cet(Gamma(1.0), 0.05, SIZE, SIZE, blur=0.0)
    black = np.count_nonzero(image == 0.0)
    expected = 0.05 * SIZE * SIZE
    assert 0.95 * expected < black <= expected


@pytest.mark.parametrize("op", [Gamma(1.5), Gamma(3.5), PiecewiseLinear(((0, 0), (0.6, 0.1), (1, 1)))])
@pytest.mark.parametrize("density", [0.25, 1.0])
def test_bands_never_get_darker_as_v_grows(op, density):
    # Where the operator is linear the expected tone is flat: allow grain noise of 2%.
    means = band_means(cet(op, density, 512, 512, seed=3), bands=8)
    assert np.all(np.diff(means) >= -0.02), means
    assert means[-1] > means[0] + 0.1


def test_higher_density_is_darker_in_every_band():
    op = Gamma(2.5)
    sparse, dense = (band_means(cet(op, d, SIZE, SIZE, seed=1)) for d in (0.3, 1.2))
    assert np.all(dense < sparse)


def test_larger_gamma_pushes_grains_toward_dark_rows():
    def darkness_centroid(image):
        darkness = (1.0 - image).sum(axis=1)
        v = (np.arange(image.shape[0]) + 0.5) / image.shape[0]
        return (darkness * v).sum() / darkness.sum()

    centroids = [darkness_centroid(cet(Gamma(g), 0.5, SIZE, SIZE, blur=0.0)) for g in (1.0, 2.0, 3.5)]
    assert centroids[0] == pytest.approx(0.5, abs=0.01)  # gamma 1: grains uniform in v
    assert centroids[0] > centroids[1] > centroids[2]


def test_step_operator_puts_grains_on_its_tone_rows_only():
    # A step maps every grain's y to one of its levels + 1 tones, so only those rows get grain
    # (which is why a toon step belongs on the model; its texture is a few lines).
    image = cet(Step(3), 0.5, SIZE, 3 * 64 + 1, blur=0.0)
    dark_rows = np.flatnonzero(image.min(axis=1) < 1.0)
    assert dark_rows.tolist() == [0, 64, 128, 192]


def test_no_seam_where_u_wraps():
    image = cet(Gamma(2.5), 0.7, SIZE, SIZE, blur=1.2, seed=5)
    steps = np.abs(np.diff(image, axis=1)).mean(axis=0)  # one figure per interior column pair
    seam = np.abs(image[:, 0] - image[:, -1]).mean()
    assert abs(seam - steps.mean()) < 4 * steps.std()


def test_seam_check_detects_a_texture_that_does_not_wrap():
    # The check above must be able to fail: blur without wrapping makes the edges differ.
    from charcoal.textures.filters import gaussian_blur

    raw = cet(Gamma(2.5), 0.7, SIZE, SIZE, blur=0.0, seed=5)
    image = gaussian_blur(raw, 1.2, wrap_rows=False, wrap_cols=False)
    steps = np.abs(np.diff(image, axis=1)).mean(axis=0)
    seam = np.abs(image[:, 0] - image[:, -1]).mean()
    assert abs(seam - steps.mean()) > 4 * steps.std()


def test_v_does_not_wrap():
    # The darkest rows (v = 0) must not bleed into the lightest (v = 1).
    image = cet(Gamma(3.5), 2.0, SIZE, SIZE, blur=2.0)
    assert image[-4:].mean() > image[:4].mean() + 0.4


def test_same_seed_same_bytes_other_seed_other_bytes():
    a = cet(Gamma(2.5), 1.0, 128, 128, seed=11)
    b = cet(Gamma(2.5), 1.0, 128, 128, seed=11)
    c = cet(Gamma(2.5), 1.0, 128, 128, seed=12)
    assert a.tobytes() == b.tobytes()
    assert a.tobytes() != c.tobytes()


def test_grain_size_covers_a_disc():
    assert grain_offsets(1.0) == [(0, 0)]
    assert len(grain_offsets(2.0)) == 5 and len(grain_offsets(3.0)) == 9
    small, large = (cet(Gamma(1.0), 0.05, SIZE, SIZE, grain_size=s, blur=0) for s in (1.0, 3.0))
    assert large.mean() < small.mean() - 0.2


@pytest.mark.parametrize(
    "kwargs, name",
    [
        ({"density": -1}, "density"),
        ({"density": float("nan")}, "density"),
        ({"width": 1}, "width"),
        ({"height": 3.5}, "height"),
        ({"grain_size": 0.5}, "grain_size"),
        ({"blur": -1}, "blur"),
        ({"seed": -1}, "seed"),
        ({"width": 4096, "height": 4096}, "texels"),
    ],
)
def test_invalid_parameters(kwargs, name):
    with pytest.raises(ValueError, match=name):
        cet(Gamma(2.0), **kwargs)


def test_operator_must_be_an_operator():
    with pytest.raises(ValueError, match="operator"):
        cet(lambda x: x)
