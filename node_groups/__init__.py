"""Pure descriptions of Charcoal's node graphs (no bpy): specs, settings, validation, layout."""

from .charcoal_material import material_spec
from .charcoal_shader import enhance_spec, smudge_spec
from .settings import PRESETS, STYLE_PAPER, CharcoalSettings
from .spec import GraphSpec, SpecError, layout, signature, validate

__all__ = ["CharcoalSettings", "PRESETS", "STYLE_PAPER", "GraphSpec", "SpecError", "enhance_spec", "smudge_spec",
           "material_spec", "layout", "signature", "validate"]
