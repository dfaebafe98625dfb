"""Layer 10, cli: ``python -m scenegraph`` / ``scenegraph`` (``tree``, ``snapshot``).

May import: every layer.
"""
