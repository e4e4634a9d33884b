"""Colour management for charcoal drawings.

The look is designed in display values, like the paper's framebuffer: tone 0.5 must show as
mid grey (byte 128), not as AgX or Filmic re-map it. The material encodes its output for the
'Standard' view transform (sRGB curve only, no tone mapping); applying the material sets it.
"""

from __future__ import annotations

VIEW_TRANSFORM = "Standard"


def use_display_values(scene) -> str | None:
    """Set the scene to 'Standard' with no look, exposure 0 and gamma 1.

    Returns a message for the user when something changed, else None.
    """
    view = scene.view_settings
    before = (view.view_transform, view.look, view.exposure, view.gamma)
    view.view_transform = VIEW_TRANSFORM
    view.look = "None"
    view.exposure = 0.0
    view.gamma = 1.0
    try:
        scene.display_settings.display_device = "sRGB"
    except TypeError:  # a config without that display name keeps its own
        pass
    if before != (VIEW_TRANSFORM, "None", 0.0, 1.0):
        return (f"view transform set to '{VIEW_TRANSFORM}' (was '{before[0]}'): charcoal tones are "
                f"display values, which AgX/Filmic would re-map")
    return None
