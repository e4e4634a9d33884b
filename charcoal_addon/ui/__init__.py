"""The artist's side: properties, panels, operators, handlers, styles. Talks to the engine
through `charcoal_addon.api` (and reads engine constants).
"""
