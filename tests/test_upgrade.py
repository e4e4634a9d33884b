"""A .blend saved by v0.1 (tests/data/v0_1_material.blend, made with bpy 4.2 so both Blender
versions open it) still opens: its settings read back, its lost textures are regenerated,
and it renders a drawing."""

from pathlib import Path

import numpy as np
import pytest

from scenes import render

pytestmark = pytest.mark.blender

FIXTURE = Path(__file__).resolve().parent / "data" / "v0_1_material.blend"


def test_v0_1_file_opens_reads_back_and_renders(bpy_module, tmp_path):
    bpy = bpy_module
    from charcoal.charcoal_addon import api
    from charcoal.charcoal_addon.engine import material as charcoal_material
    from charcoal.charcoal_addon.ui import handlers
    from charcoal.node_groups.charcoal_shader import ENHANCE_VERSION

    bpy.ops.wm.open_mainfile(filepath=str(FIXTURE))
    material = bpy.data.materials["Charcoal"]
    before = api.settings_of(material)  # read as saved, before any upgrade
    assert charcoal_material.needs_upgrade(material)
    handlers.after_load()  # what the add-on's load handler does after a file loads
    assert not charcoal_material.needs_upgrade(material)
    assert bpy.data.node_groups["Charcoal Enhance"]["charcoal_version"] == ENHANCE_VERSION
    settings = api.settings_of(material)
    assert settings == before
    # The file was made with preset "smudged", gamma=3.0, stroke_angle=30.0.
    assert (settings.gamma, settings.stroke_angle, settings.density, settings.smudge) == (3.0, 30.0, 1.2, 1.0)
    assert settings.texture_operator == {"kind": "gamma", "gamma": 3.0}
    image = material.node_tree.nodes["Grain Texture"].image
    assert image is not None and image.packed_file is not None and tuple(image.size) == (512, 512)
    paper = api.paper_settings(bpy.context.scene)
    assert (paper.strength, paper.coarseness, paper.depth) == (0.8, 2.0, 0.3)
    # Still a working material: configure it and draw.
    api.configure(material, gamma=2.0)
    assert api.settings_of(material).gamma == 2.0
    pixels = render(tmp_path, "v0_1", samples=1)
    background = np.median(pixels[:2])  # the start-up file's grey world, under the paper
    drawn = np.abs(pixels - background) > 0.1
    assert drawn.mean() > 0.02  # the cube (about 3% of the frame) is drawn over it
    assert pixels[drawn].std() > 0.02  # in grain and tones, not one flat colour
