"""Count the properties of the public classes (``scenegraph.__all__``) that have no docstring.

Usage: ``python tools/property_docs.py [--list]``.  Prints ``<undocumented> of <total> properties have no
docstring``; ``--list`` also names each undocumented one (``Class.name``).  A property inherited by several
public classes counts once, where it is defined.
"""

from __future__ import annotations

import inspect
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))


def properties():
    """Yield ``(qualified name, property)`` once per property defined by a public class or its bases."""
    import scenegraph

    seen = set()
    for name in scenegraph.__all__:
        cls = getattr(scenegraph, name)
        if not inspect.isclass(cls):
            continue
        for klass in cls.__mro__:
            if not klass.__module__.startswith("scenegraph"):
                continue
            for attr, value in vars(klass).items():
                if isinstance(value, property) and (klass, attr) not in seen:
                    seen.add((klass, attr))
                    yield f"{klass.__name__}.{attr}", value


def main(argv: list[str]) -> int:
    found = list(properties())
    missing = sorted(name for name, prop in found if not (prop.__doc__ or "").strip())
    generic = sorted(name for name, prop in found if (prop.__doc__ or "").startswith("Property over"))
    if "--list" in argv:
        print("\n".join(missing))
    print(f"{len(missing)} of {len(found)} properties have no docstring")
    print(f"{len(generic)} of {len(found)} start with the generic 'Property over ...' line")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
