"""Texture memory: the peak resident memory of loading, building and drawing one large texture.

Prints, for an RGBA PNG of SIDE x SIDE pixels (default 8192: 256 MiB of raw
RGBA texels, the largest texture ``TextureLoader`` accepts), the peak RSS
(``resource.getrusage(RUSAGE_SELF).ru_maxrss``) of a fresh Python process
that stops after each stage, without and with ``TextureLoader.GENERATE_MIPMAP``:

``baseline``  the imports (scenegraph, numpy, PIL) and nothing else;
``load``      ``TextureLoader(path[, GENERATE_MIPMAP])``: the file decoded;
``texture``   ``loader.getTexture()``: the level ImageComponent2Ds built;
``render``    one 64x64 ``scenegraph.snapshot`` of a Sphere with that texture
              (REPLACE): the upload through the backend into the GL driver.

The parent process stays small (the PNG is written by a child of its own),
because Linux carries a process's peak RSS into the children it forks.  Each
figure is printed as MiB and as a multiple of the raw RGBA bytes above
the baseline.  On a software GL (Mesa llvmpipe) the driver's own copy of the
texture (+1/3 with mipmaps) lives in the process's memory and counts in the
``render`` figure; on a GPU it lives in video memory instead.

    python benchmarks/bench_texture_memory.py [--side 8192] [--stages baseline,load,texture,render]

Not a timed test: it prints figures, it asserts nothing.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

MIB = 1024 * 1024
STAGES = ("baseline", "load", "texture", "gl", "render")

# Runs in a fresh interpreter: argv = path, stage, mipmap (0/1); prints {"maxrss_kib": ...}.
_CHILD = r"""
import json, resource, sys
path, stage, mipmap = sys.argv[1], sys.argv[2], sys.argv[3] == "1"
import numpy, PIL.Image
import scenegraph
from scenegraph import TextureLoader
if stage in ("load", "texture", "render"):
    loader = TextureLoader(path, TextureLoader.GENERATE_MIPMAP if mipmap else 0)
if stage in ("texture", "render"):
    texture = loader.getTexture()
if stage in ("gl", "render"):
    from scenegraph import Appearance, Primitive, Sphere
    ap = Appearance()
    if stage == "render":
        ap.setTexture(texture)
    scenegraph.snapshot(Sphere(0.4, Primitive.GENERATE_TEXTURE_COORDS, 8, ap), size=(64, 64))
print(json.dumps({"maxrss_kib": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss}))
"""


def make_png(path: Path, side: int) -> None:
    """An RGBA PNG of side x side pixels: a colour gradient with a checker alpha (compresses well)."""
    import numpy as np
    from PIL import Image

    ramp = (np.arange(side, dtype=np.uint32) * 255 // max(side - 1, 1)).astype(np.uint8)
    image = np.empty((side, side, 4), np.uint8)
    image[..., 0] = ramp[None, :]
    image[..., 1] = ramp[:, None]
    image[..., 2] = 128
    squares = (np.arange(side)[:, None] // 64) + (np.arange(side)[None, :] // 64)
    image[..., 3] = np.where(squares % 2, 255, 192)
    Image.fromarray(image, "RGBA").save(path, compress_level=1)


def peak_rss_mib(path: Path, stage: str, mipmap: bool) -> float:
    """The peak RSS (MiB) of a fresh interpreter that runs ``stage`` on ``path``."""
    done = subprocess.run(
        [sys.executable, "-c", _CHILD, str(path), stage, "1" if mipmap else "0"],
        capture_output=True,
        text=True,
        timeout=900,
        env={**os.environ, "PYTHONDONTWRITEBYTECODE": "1"},
    )
    if done.returncode != 0:
        raise RuntimeError(f"stage {stage!r} (mipmap={mipmap}) failed:\n{done.stderr}")
    return json.loads(done.stdout.strip().splitlines()[-1])["maxrss_kib"] / 1024


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--side", type=int, default=8192, help="texture width = height (default 8192)")
    parser.add_argument("--stages", default=",".join(STAGES), help=f"comma-separated, of {', '.join(STAGES)}")
    parser.add_argument("--png", help="use this RGBA PNG instead of writing one")
    parser.add_argument("--write-png", metavar="PATH", help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    if args.write_png:
        make_png(Path(args.write_png), args.side)
        return
    stages = [s for s in args.stages.split(",") if s]
    unknown = sorted(set(stages) - set(STAGES))
    if unknown:
        parser.error(f"unknown stage(s) {', '.join(unknown)}; use {', '.join(STAGES)}")
    raw = args.side * args.side * 4 / MIB
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(args.png) if args.png else Path(tmp) / f"rgba_{args.side}.png"
        if not args.png:  # in a child: Linux carries a parent's peak RSS into the children it forks
            subprocess.run([sys.executable, __file__, "--write-png", str(path), "--side", str(args.side)],
                           check=True, timeout=900)
        print(f"{args.side}x{args.side} RGBA PNG ({path.stat().st_size / MIB:.1f} MiB on disk); "
              f"raw RGBA texels {raw:.0f} MiB, mip chain +1/3 = {raw * 4 / 3:.0f} MiB")
        base = peak_rss_mib(path, "baseline", False)
        print(f"{'stage':<10} {'mipmaps':<8} {'peak RSS MiB':>12} {'above baseline':>15} {'x raw RGBA':>11}")
        print(f"{'baseline':<10} {'-':<8} {base:>12.0f} {0:>15.0f} {0:>11.2f}")
        gl = None
        if "gl" in stages or "render" in stages:
            gl = peak_rss_mib(path, "gl", False)
            print(f"{'gl':<10} {'-':<8} {gl:>12.0f} {gl - base:>15.0f} {'(baseline of render)':>11}")
        for mipmap in (False, True):
            for stage in stages:
                if stage in ("baseline", "gl"):
                    continue
                peak = peak_rss_mib(path, stage, mipmap)
                extra = peak - (gl if stage == "render" else base)
                shown = "yes" if mipmap else "no"
                print(f"{stage:<10} {shown:<8} {peak:>12.0f} {extra:>15.0f} {extra / raw:>11.2f}", flush=True)


if __name__ == "__main__":
    main()
