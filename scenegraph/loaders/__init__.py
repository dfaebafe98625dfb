"""Model-file loaders (OBJ, glTF/GLB, PLY, ... through trimesh).

This package is part of the fixed layout; its classes arrive with the loaders
issue.  Nothing here is imported by the core yet.
"""
