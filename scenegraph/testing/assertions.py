"""Golden-image (snapshot) testing: compare a render with a saved PNG.

Two explicit knobs decide whether two images match:

``tolerance``
    per-channel tolerance, as a fraction of 255: a pixel *differs* when any of
    its channels differs by more than ``tolerance * 255``.
``max_fraction``
    the fraction of pixels (0..1) allowed to differ.

and one optional knob, ``max_mean_error``: the largest mean absolute error
over all channels of all pixels, in 0..255.

Images are PIL images or numpy arrays (``(h, w)``, ``(h, w, 3)`` or
``(h, w, 4)``; uint8, other integers taken as 0..255, floats as 0..1).  An RGB
image and an RGBA image compare on RGB when the RGBA one is fully opaque.

On failure :func:`assert_image_matches` writes ``<name>.actual.png``,
``<name>.expected.png`` and ``<name>.diff.png`` (the absolute difference,
amplified) where ``<name>`` is the golden's file name without ``.png``, and
raises an AssertionError giving the figures and the folder.  The folder is
``output_dir`` when given; otherwise, under the pytest plugin
(:mod:`scenegraph.pytest_plugin`), a folder in pytest's temporary directory
(``.../pytest-of-<user>/pytest-<n>/snapshot-failures<k>/``); otherwise
``$SCENEGRAPH_SNAPSHOT_DIR`` if set, else ``<system temp>/scenegraph-snapshot-failures/``.
Failure images are never written next to the goldens, so they cannot be
committed by accident.

To (re)write goldens instead of comparing, pass ``update=True``, run pytest
with ``--update-goldens`` (the plugin), or set ``SCENEGRAPH_UPDATE_GOLDENS=1``.
"""

from __future__ import annotations

import os
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

import numpy as np

__all__ = [
    "ImageDifference", "image_difference", "assert_image_matches", "load_image", "to_array", "diff_image",
    "DEFAULT_TOLERANCE", "DEFAULT_MAX_FRACTION", "DIFF_AMPLIFY",
]

#: Default per-channel tolerance (fraction of 255): 2/255 absorbs rounding, nothing visible.
DEFAULT_TOLERANCE = 2 / 255
#: Default fraction of pixels allowed to differ (three.js's screenshot tests allow 0.3 %).
DEFAULT_MAX_FRACTION = 0.003
#: Factor by which ``<name>.diff.png`` amplifies the absolute difference.
DIFF_AMPLIFY = 8

# Set by the pytest plugin for the length of a pytest run (a stack, for pytester's nested runs).
_plugin_states: list[dict] = []


def _plugin_state() -> dict:
    return _plugin_states[-1] if _plugin_states else {}


@dataclass(frozen=True)
class ImageDifference:
    """How two images of one size differ.

    ``mean_abs_error`` is the mean absolute difference over all channels of all
    pixels, in 0..255; ``max_abs_error`` the largest channel difference;
    ``differing_pixels`` the pixels with a channel differing by more than
    ``threshold`` (= ``tolerance * 255``), out of ``total_pixels``.
    """

    mean_abs_error: float
    max_abs_error: int
    differing_pixels: int
    total_pixels: int
    tolerance: float
    threshold: float

    @property
    def differing_fraction(self) -> float:
        """Fraction (0..1) of the pixels that differ by more than the tolerance."""
        return self.differing_pixels / self.total_pixels if self.total_pixels else 0.0

    def summary(self) -> str:
        return (
            f"mean abs error {self.mean_abs_error:.4f} of 255, max {self.max_abs_error}; "
            f"{self.differing_pixels} of {self.total_pixels} pixels ({100 * self.differing_fraction:.4f} %) "
            f"differ by more than {self.threshold:g} ({self.tolerance:.4g} of 255)"
        )


# -- image input ---------------------------------------------------------------
def load_image(path) -> np.ndarray:
    """A PNG (or any image PIL reads) as an ``(h, w, c)`` uint8 array."""
    from PIL import Image

    with Image.open(path) as im:
        return to_array(im)


def to_array(image) -> np.ndarray:
    """An ``(h, w, c)`` uint8 array (c = 1, 3 or 4) from a PIL image or a numpy array."""
    if hasattr(image, "getbands") and hasattr(image, "convert"):  # a PIL image
        if image.mode not in ("L", "RGB", "RGBA"):
            image = image.convert("RGBA" if "A" in image.getbands() else "RGB")
        arr = np.asarray(image)
    else:
        arr = np.asarray(image)
    if arr.ndim == 2:
        arr = arr[:, :, None]
    if arr.ndim != 3 or arr.shape[2] not in (1, 3, 4):
        raise ValueError(f"expected an image of shape (h, w), (h, w, 3) or (h, w, 4), got shape {arr.shape}")
    if arr.dtype == np.uint8:
        return arr
    if arr.dtype.kind == "f":
        return np.clip(np.rint(arr * 255.0), 0, 255).astype(np.uint8)
    if arr.dtype.kind in "iu":
        return np.clip(arr, 0, 255).astype(np.uint8)
    raise TypeError(f"expected a numeric image array, got dtype {arr.dtype}")


def _common_channels(a: np.ndarray, b: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    if a.shape[2] == b.shape[2]:
        return a, b
    pair = []
    for x in (a, b):
        if x.shape[2] == 4:
            if not np.all(x[:, :, 3] == 255):
                raise AssertionError("cannot compare an RGBA image with transparent pixels to an RGB image")
            x = x[:, :, :3]
        if x.shape[2] == 1:
            x = np.repeat(x, 3, axis=2)
        pair.append(x)
    return pair[0], pair[1]


def _check_fraction(value: float, name: str) -> float:
    value = float(value)
    if not 0.0 <= value <= 1.0:
        raise ValueError(f"{name} is a fraction in [0, 1] (of 255 for tolerance), got {value}")
    return value


# -- comparison ----------------------------------------------------------------
def image_difference(a, b, tolerance: float = DEFAULT_TOLERANCE) -> ImageDifference:
    """The figures of how image ``a`` differs from image ``b`` (same size).

    Parameters
    ----------
    a, b : PIL.Image.Image or numpy.ndarray
        The images; see the module docstring for the accepted forms.
    tolerance : float
        Per-channel tolerance as a fraction of 255: a pixel differs when one of
        its channels differs by more than ``tolerance * 255``.

    Raises
    ------
    ValueError
        When the images are not the same size.
    """
    tolerance = _check_fraction(tolerance, "tolerance")
    a, b = _common_channels(to_array(a), to_array(b))
    if a.shape[:2] != b.shape[:2]:
        raise ValueError(f"image sizes differ: {_size(a)} vs {_size(b)}")
    delta = np.abs(a.astype(np.int16) - b.astype(np.int16))
    threshold = tolerance * 255.0
    differing = int(np.count_nonzero(delta.max(axis=2) > threshold))
    return ImageDifference(
        mean_abs_error=float(delta.mean()) if delta.size else 0.0,
        max_abs_error=int(delta.max()) if delta.size else 0,
        differing_pixels=differing,
        total_pixels=int(a.shape[0] * a.shape[1]),
        tolerance=tolerance,
        threshold=threshold,
    )


def _size(arr: np.ndarray) -> str:
    return f"{arr.shape[1]}x{arr.shape[0]}"


def _save(arr: np.ndarray, path: Path) -> None:
    from PIL import Image

    path.parent.mkdir(parents=True, exist_ok=True)
    Image.fromarray(arr[:, :, 0] if arr.shape[2] == 1 else arr).save(path)


def diff_image(a: np.ndarray, b: np.ndarray, amplify: int = DIFF_AMPLIFY) -> np.ndarray:
    """``|a - b| * amplify`` clipped to 255 (RGB, opaque), for looking at where images differ."""
    a, b = _common_channels(to_array(a), to_array(b))
    delta = np.abs(a.astype(np.int16) - b.astype(np.int16))[:, :, :3]
    if delta.shape[2] == 1:
        delta = np.repeat(delta, 3, axis=2)
    return np.clip(delta * amplify, 0, 255).astype(np.uint8)


def _default_output_dir() -> Path:
    root: Callable[[], Path] | None = _plugin_state().get("output_root")
    if root is not None:
        return Path(root())
    env = os.environ.get("SCENEGRAPH_SNAPSHOT_DIR")
    return Path(env) if env else Path(tempfile.gettempdir()) / "scenegraph-snapshot-failures"


def _update_requested(update: bool | None) -> bool:
    if update is not None:
        return bool(update)
    if _plugin_state().get("update"):
        return True
    return os.environ.get("SCENEGRAPH_UPDATE_GOLDENS", "").strip().lower() in ("1", "true", "yes", "on")


def _write_failure(out: Path, name: str, actual, expected) -> list[Path]:
    written = [out / f"{name}.actual.png"]
    _save(actual, written[0])
    if expected is not None:
        written.append(out / f"{name}.expected.png")
        _save(expected, written[1])
        if expected.shape[:2] == actual.shape[:2]:
            written.append(out / f"{name}.diff.png")
            _save(diff_image(actual, expected), written[2])
    return written


def assert_image_matches(
    image,
    golden_path,
    *,
    tolerance: float = DEFAULT_TOLERANCE,
    max_fraction: float = DEFAULT_MAX_FRACTION,
    max_mean_error: float | None = None,
    output_dir=None,
    update: bool | None = None,
) -> ImageDifference | None:
    """Assert that ``image`` matches the golden PNG at ``golden_path``.

    Parameters
    ----------
    image : PIL.Image.Image or numpy.ndarray
        The rendered image.
    golden_path : str or os.PathLike
        The golden PNG.
    tolerance : float
        Per-channel tolerance, a fraction of 255 (default 2/255): a pixel
        differs when any channel differs by more than ``tolerance * 255``.
    max_fraction : float
        Fraction of pixels allowed to differ (default 0.003).
    max_mean_error : float, optional
        Largest allowed mean absolute error over all channels, in 0..255.
    output_dir : str or os.PathLike, optional
        Where failure images go (see the module docstring for the default).
    update : bool, optional
        True: write ``image`` as the golden and pass.  None (default): update
        when the pytest plugin's ``--update-goldens`` is on or
        ``SCENEGRAPH_UPDATE_GOLDENS`` is set; False: always compare.

    Returns
    -------
    ImageDifference or None
        The figures when compared, None when the golden was (re)written.

    Raises
    ------
    AssertionError
        When the golden is missing, the sizes differ, or a knob is exceeded;
        the message gives the figures and where the failure images are.
    """
    golden_path = Path(golden_path)
    actual = to_array(image)
    tolerance = _check_fraction(tolerance, "tolerance")
    max_fraction = _check_fraction(max_fraction, "max_fraction")
    if _update_requested(update):
        _save(actual, golden_path)
        return None
    name = golden_path.name[:-4] if golden_path.name.lower().endswith(".png") else golden_path.name
    out = Path(output_dir) if output_dir is not None else _default_output_dir()
    hint = "(run pytest with --update-goldens, or pass update=True, to write it)"
    if not golden_path.exists():
        written = _write_failure(out, name, actual, None)
        raise AssertionError(
            f"golden image {golden_path} does not exist {hint}; actual image written to {written[0]}"
        )
    expected = load_image(golden_path)
    if actual.shape[:2] != expected.shape[:2]:
        _write_failure(out, name, actual, expected)
        raise AssertionError(
            f"image size {_size(actual)} differs from the golden's {_size(expected)} ({golden_path}); "
            f"actual and expected images written to {out}"
        )
    try:
        diff = image_difference(actual, expected, tolerance)
    except AssertionError as exc:  # RGBA with transparency vs RGB
        raise AssertionError(f"{golden_path}: {exc}") from None
    problems = []
    if diff.differing_fraction > max_fraction:
        problems.append(f"differing fraction {diff.differing_fraction:.6f} > max_fraction {max_fraction:g}")
    if max_mean_error is not None and diff.mean_abs_error > max_mean_error:
        problems.append(f"mean abs error {diff.mean_abs_error:.4f} > max_mean_error {max_mean_error:g}")
    if problems:
        _write_failure(out, name, actual, expected)
        raise AssertionError(
            f"image does not match golden {golden_path}: {'; '.join(problems)}.\n"
            f"  {diff.summary()}.\n"
            f"  wrote {name}.actual.png, {name}.expected.png, {name}.diff.png "
            f"(difference x{DIFF_AMPLIFY}) to {out}\n"
            f"  if the change is intended, {hint[1:-1]}"
        )
    return diff
