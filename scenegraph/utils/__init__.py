"""Layer 8, utils: Java3D's ``com.sun.j3d.utils`` (behaviors, geometry, image, universe).

May import: :mod:`scenegraph.view` and the layers below it.
"""
