"""Behaviors, Alpha and interpolators (Java3D's animation model).

This package is part of the fixed layout; its classes arrive with the behaviors
issue.  Nothing here is imported by the core yet.
"""
