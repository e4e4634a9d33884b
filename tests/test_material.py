"""The Charcoal material, rendered with EEVEE: shade, operators, grain, smudge, closure."""

import numpy as np
import pytest

from scenes import (
    block_means,
    high_frequency_energy,
    rank_correlation,
    render,
    sphere_normal_dot_view,
    sphere_scene,
    sun_rotation_towards,
)

# These tests hold the paper's own pipeline (Figure 2's stages, the CET lookup, smudge): the
# exact-lookup grain mode with the v0.1 defaults (headlight, gamma 2.5, 2 px per texel), unless
# a test says otherwise. The default strokes mode has its own tests (test_strokes.py).
PAPER_MODE = dict(grain_mode="paper", light="headlight", gamma=2.5, grain_scale=2.0, reflected_light=0.0,
                  simplify="off")


@pytest.fixture(autouse=True)
def paper_mode(monkeypatch):
    from charcoal.charcoal_addon import api

    apply = api.apply

    def apply_paper_mode(objects=None, settings=None, **changes):
        if settings is None and "preset" not in changes:
            changes = {**PAPER_MODE, **changes}
        return apply(objects, settings, **changes)

    monkeypatch.setattr(api, "apply", apply_paper_mode)


def paper_settings(**changes):
    from charcoal.charcoal_addon import api

    return api.CharcoalSettings(**{**PAPER_MODE, **changes})


SIZE, ORTHO = 96, 2.4

pytestmark = pytest.mark.blender


@pytest.fixture
def sphere(bpy_module):
    return sphere_scene(SIZE, ORTHO)


def n_dot_l():
    return sphere_normal_dot_view(SIZE, ORTHO)


@pytest.mark.parametrize(
    "changes",
    [
        {"operator": "gamma", "gamma": 2.5},
        {"operator": "gamma", "gamma": 1.0},
        {"operator": "curve", "curve": ((0.0, 0.0), (0.3, 0.05), (0.6, 0.5), (1.0, 1.0))},
    ],
    ids=["gamma2.5", "gamma1", "curve"],
)
def test_enhanced_stage_is_the_operator_of_n_dot_l(sphere, tmp_path, changes):
    from charcoal.charcoal_addon import api

    scene, obj = sphere
    settings = paper_settings(stage="enhanced", **changes)
    api.apply([obj], settings)
    image = render(tmp_path, "enhanced", scene)
    shade, radius = n_dot_l()
    expected = settings.model_operator()(shade)
    inside = radius < 0.93  # rim pixels mix sphere and background
    error = np.abs(image[inside] - expected[inside]) * 255
    assert error.max() <= 2.0, f"max error {error.max():.2f}/255"


def test_shade_stage_is_n_dot_l_without_banding(sphere, tmp_path):
    # A coarse sphere: per-pixel normals (not per-vertex colours) keep the shade smooth.
    from charcoal.charcoal_addon import api
    import bpy

    scene, obj = sphere
    bpy.data.objects.remove(obj)
    bpy.ops.mesh.primitive_uv_sphere_add(segments=24, ring_count=12, radius=1.0)
    coarse = bpy.context.active_object
    for poly in coarse.data.polygons:
        poly.use_smooth = True
    api.apply([coarse], stage="shade")
    image = render(tmp_path, "shade", scene)
    shade, radius = n_dot_l()
    inside = radius < 0.6
    # Gouraud shading of 24 segments would leave steps of several levels between facets.
    assert np.abs(image[inside] - shade[inside]).max() * 255 < 6.0
    row = image[SIZE // 2, SIZE // 4 : SIZE // 2]
    assert np.all(np.diff(row) >= -1.5 / 255)  # monotone towards the centre: no bands


def test_larger_gamma_darkens_the_mid_tones(sphere, tmp_path):
    from charcoal.charcoal_addon import api

    scene, obj = sphere
    shade, radius = n_dot_l()
    mid = (shade > 0.3) & (shade < 0.7) & (radius < 0.93)
    means = []
    for gamma in (1.5, 3.5):
        api.apply([obj], gamma=gamma, smudge=1.0)
        means.append(render(tmp_path, f"g{gamma}", scene)[mid].mean())
    assert means[1] < means[0] - 0.1


def test_final_tone_follows_the_enhanced_shade(sphere, tmp_path):
    from charcoal.charcoal_addon import api

    scene, obj = sphere
    mat = api.apply([obj], smudge=0.0, density=1.0, stage="enhanced")
    enhanced = render(tmp_path, "enhanced", scene)
    api.configure(mat, stage="final")
    final = render(tmp_path, "final", scene)
    shade, radius = n_dot_l()
    inside = block_means((radius < 0.9).astype(float), 8) == 1.0
    rho = rank_correlation(block_means(final, 8)[inside], block_means(enhanced, 8)[inside])
    assert rho > 0.85


def test_smudge_lowers_high_frequency_energy(sphere, tmp_path):
    from charcoal.charcoal_addon import api

    scene, obj = sphere
    mat = api.apply([obj], smudge=0.0, density=1.0)
    grainy = render(tmp_path, "grainy", scene)
    api.configure(mat, smudge=1.0)
    smudged = render(tmp_path, "smudged", scene)
    _, radius = n_dot_l()
    window = slice(SIZE // 4, 3 * SIZE // 4)
    assert radius[window, window].max() < 0.95
    assert high_frequency_energy(smudged[window, window]) < 0.7 * high_frequency_energy(grainy[window, window])


def _lit_and_dark_rims(image, radius, light_x):
    """Mean of the rim band on the lit side (x towards the light) and on the far side."""
    size = image.shape[0]
    x = (np.arange(size) + 0.5 - size / 2)[None, :].repeat(size, 0)
    band = (radius > 0.8) & (radius < 0.92)
    lit = band & (np.sign(x) == np.sign(light_x)) & (np.abs(x) > size * 0.3)
    dark = band & (np.sign(x) != np.sign(light_x)) & (np.abs(x) > size * 0.3)
    return image[lit].mean(), image[dark].mean()


def test_closure_dissolves_the_lit_silhouette(sphere, tmp_path):
    import bpy

    from charcoal.charcoal_addon import api

    from charcoal.charcoal_addon.batch import scene_setup

    scene, obj = sphere
    sun = scene_setup.add_sun(scene, rotation=sun_rotation_towards((1.0, 0.0, 0.35)))
    bpy.context.view_layer.update()
    _, radius = n_dot_l()
    # The paper's closure settings: low density, high contrast, no smudge.
    mat = api.apply([obj], light="sun", sun=sun.name, gamma=3.5, density=0.25, smudge=0.0)
    closure = render(tmp_path, "closure", scene, samples=4)
    lit, dark = _lit_and_dark_rims(closure, radius, light_x=1.0)
    assert 1.0 - lit < 0.2  # lit rim nearly as white as the paper: no line there
    assert 1.0 - dark > 0.6  # the shadow side still closes the form
    # Smudged, dense charcoal keeps a visible edge on the lit side too.
    api.configure(mat, gamma=1.5, density=2.0, smudge=1.0)
    heavy = render(tmp_path, "heavy", scene, samples=4)
    assert 1.0 - _lit_and_dark_rims(heavy, radius, light_x=1.0)[0] > 2 * (1.0 - lit)


def test_sun_direction_follows_the_animated_sun(sphere, tmp_path):

    from charcoal.charcoal_addon import api

    from charcoal.charcoal_addon.batch import scene_setup

    scene, obj = sphere
    sun = scene_setup.add_sun(scene)
    directions = {1: (0.6, 0.3, 0.75), 10: (-0.5, -0.4, 0.77)}
    for frame, direction in directions.items():
        sun.rotation_euler = sun_rotation_towards(direction)
        sun.keyframe_insert("rotation_euler", frame=frame)
    api.apply([obj], light="sun", sun=sun.name, stage="shade")
    centres = (np.arange(SIZE) + 0.5 - SIZE / 2) / SIZE * ORTHO
    x, y = centres[None, :], -centres[:, None]
    z = np.sqrt(np.clip(1 - x * x - y * y, 0, 1))
    inside = (x * x + y * y) < 0.85
    for frame, direction in directions.items():
        scene.frame_set(frame)
        image = render(tmp_path, f"sun{frame}", scene)
        d = np.array(direction) / np.linalg.norm(direction)
        expected = np.clip(x * d[0] + y * d[1] + z * d[2], 0, 1)
        assert np.abs(image[inside] - expected[inside]).max() * 255 <= 3.0, frame


def test_scene_lights_through_shader_to_rgb(sphere, tmp_path):
    from charcoal.charcoal_addon import api
    from charcoal.charcoal_addon.batch import scene_setup

    scene, obj = sphere
    scene_setup.add_sun(scene, rotation=(0.0, 0.0, 0.0))  # light from the camera's side (+Z)
    api.apply([obj], light="scene", stage="shade")
    image = render(tmp_path, "scene", scene)
    shade, radius = n_dot_l()
    inside = radius < 0.9
    # EEVEE's diffuse lighting of a white surface under a sun of strength 1 is N.L.
    assert np.abs(image[inside] - shade[inside]).mean() < 0.03
    assert rank_correlation(image[inside], shade[inside]) > 0.98


def test_headlight_renders_in_cycles(sphere, tmp_path):
    from charcoal.charcoal_addon import api

    scene, obj = sphere
    scene.cycles.device = "CPU"
    api.apply([obj], stage="shade")
    path = api.render(tmp_path / "cycles.png", scene=scene, samples=1, engine="CYCLES")
    from scenes import image_array

    image = image_array(path)
    shade, radius = n_dot_l()
    inside = radius < 0.9
    assert np.abs(image[inside] - shade[inside]).mean() * 255 < 3.0


def _flat_card_scene(bpy_module):
    """A square facing the orthographic camera: N.L is 1 everywhere, so only u and the
    jitter vary the grain and a translation shows up as a pure shift."""
    import bpy

    scene, sphere = sphere_scene(SIZE, ORTHO)
    bpy.data.objects.remove(sphere)
    bpy.ops.mesh.primitive_plane_add(size=4.0)
    return scene, bpy.context.active_object


@pytest.mark.parametrize("space", ["object", "screen"])
def test_object_grain_moves_with_the_object_screen_grain_stays(bpy_module, tmp_path, space):
    import bpy

    from charcoal.charcoal_addon import api

    scene, card = _flat_card_scene(bpy_module)
    api.apply([card], grain_space=space, stage="grain", density=4.0, gamma=1.5, grain_scale=1.5)
    before = render(tmp_path, "before", scene)
    shift = 6  # pixels
    card.location.x += shift * ORTHO / SIZE
    bpy.context.view_layer.update()
    after = render(tmp_path, "after", scene)
    window = slice(10, SIZE - 10)
    still = np.corrcoef(before[window, window].ravel(), after[window, window].ravel())[0, 1]
    moved = np.corrcoef(before[window, 10 - shift : SIZE - 10 - shift].ravel(),
                        after[window, window].ravel())[0, 1]
    assert before[window, window].std() > 0.05  # there is grain to follow
    if space == "object":
        assert moved > 0.9 and still < 0.5
    else:
        assert still > 0.9 and moved < 0.5


def test_enhanced_stage_bands_the_operator(sphere, tmp_path):
    """Banding groups C(N.L) into levels + 1 tones (mixed with C itself): the node graph draws
    the model operator, bands included (away from the bands' edges, where a pixel's N.L within
    a rounding of the edge may fall either way)."""
    from charcoal.charcoal_addon import api

    scene, obj = sphere
    settings = paper_settings(stage="enhanced", operator="gamma", gamma=1.3, banding=0.75, levels=3)
    api.apply([obj], settings)
    image = render(tmp_path, "banded", scene)
    shade, radius = n_dot_l()
    smooth = shade.clip(0.0, 1.0) ** 1.3
    off_edges = np.abs(smooth * 4.0 - np.round(smooth * 4.0)) > 0.03
    inside = (radius < 0.93) & off_edges
    expected = settings.model_operator()(shade)
    error = np.abs(image[inside] - expected[inside]) * 255
    assert error.max() <= 2.0, f"max error {error.max():.2f}/255"
    assert np.abs(expected[inside] - smooth[inside]).max() > 0.15  # the bands are there to find (0.75 x 0.25 at most)
