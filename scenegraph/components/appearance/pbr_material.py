"""``PBRMaterial``: a glTF 2.0 metallic-roughness material (a scenegraph extension, not a Java3D class)."""

from __future__ import annotations

import numbers

import numpy as np

from ..._naming import camel_name, java_property, python_only
from ..._validate import finite_float
from ...exceptions import IllegalArgumentException
from ...core._accessors import named, raises_doc, type_error
from ...core.clone import get_node_component
from ...core.scene_graph_object import NodeComponent, describe
from ...math.vecmath import to_floats
from ..texture import Texture2D

__all__ = ["PBRMaterial"]

_ALPHA_MODES = ("OPAQUE", "MASK", "BLEND")
_TEXTURES = (
    "base_color_texture", "metallic_roughness_texture", "normal_texture", "occlusion_texture", "emissive_texture",
)  # fmt: skip


def _number(obj, what, value) -> float:
    """A finite float, rounded to float32 (glTF's ``number``); TypeError for a non-number."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
        raise type_error(obj, what, "a float", value)
    return finite_float(float(value), f"{describe(obj)}: {what}")


def _in_range(obj, what, value, lo=0.0, hi=1.0) -> float:
    value = _number(obj, what, value)
    if not lo <= value <= hi:
        raise IllegalArgumentException(f"{describe(obj)}: {what}({value}): must lie in [{lo}, {hi}]")
    return value


def _factor(lo=0.0, hi=1.0, doc=""):
    def coerce(obj, what, value):
        return _in_range(obj, what, value, lo, hi)

    coerce.kind, coerce.doc = "float", doc
    return coerce


def _finite(obj, what, value):
    return _number(obj, what, value)


_finite.kind, _finite.doc = "float", "any finite float"


def _color(size: int, hi, doc: str):
    """A colour of ``size`` components, each in [0, hi] (hi None: any value >= 0); a 3-colour given to
    a 4-colour gets alpha 1."""

    def coerce(obj, what, value):
        label, sizes = f"{describe(obj)}: {what}", ((3, 4) if size == 4 else (3,))
        count = len(getattr(value, "_v", ())) or (len(value) if hasattr(value, "__len__") else 0)
        if isinstance(value, (str, bytes)) or count not in sizes:
            forms = " or ".join(f"{n}" for n in sizes)
            raise type_error(obj, what, f"a colour or a sequence of {forms} floats", value)
        values = list(to_floats(value, count, label))
        if len(values) == 3 and size == 4:
            values.append(1.0)
        top = float("inf") if hi is None else hi
        return tuple(_in_range(obj, what, v, 0.0, top) for v in values)

    coerce.kind, coerce.doc = f"tuple of {size} floats", doc
    return coerce


def _alpha_mode(obj, what, value) -> str:
    if not isinstance(value, str):
        raise type_error(obj, what, 'one of "OPAQUE", "MASK", "BLEND"', value)
    mode = value.upper()
    if mode not in _ALPHA_MODES:
        raise IllegalArgumentException(
            f'{describe(obj)}: {what}({value!r}): must be one of "OPAQUE", "MASK", "BLEND" (glTF alphaMode)'
        )
    return mode


_alpha_mode.kind, _alpha_mode.doc = "str", 'one of "OPAQUE", "MASK", "BLEND" (case-insensitive, stored upper-case)'


def _boolean(obj, what, value) -> bool:
    if isinstance(value, (bool, np.bool_, numbers.Integral)):
        return bool(value)
    raise type_error(obj, what, "a bool", value)


_boolean.kind, _boolean.doc = "bool", ""


def _pair(stem: str, cap: str, coerce, doc: str):
    """A guarded ``get_<stem>``/``set_<stem>`` pair over ``self._<stem>`` (ALLOW_<cap>_READ/WRITE)."""
    attr, read, write = "_" + stem, f"ALLOW_{cap}_READ", f"ALLOW_{cap}_WRITE"
    jget, jset = camel_name("get_" + stem), camel_name("set_" + stem)
    rule = getattr(coerce, "doc", "")

    def getter(self):
        self._check_cap(getattr(self, read), jget)
        return getattr(self, attr)

    def setter(self, value):
        self._check_cap(getattr(self, write), jset)
        setattr(self, attr, coerce(self, jset, value))
        self._changed()

    getter = named(getter, "get_" + stem, f"{doc[:1].upper() + doc[1:]}.\n\nReturns\n-------\n{coerce.kind}"
                   + raises_doc(read))  # fmt: skip
    setter = named(
        setter,
        "set_" + stem,
        f"Set {doc}.\n\nParameters\n----------\nvalue : {coerce.kind}\n    "
        + (rule[:1].upper() + rule[1:] + "." if rule else "The new value.")
        + raises_doc(write, "If the value is out of range." if rule else "")
        + "\nTypeError\n    If the value has the wrong type.",
    )
    return getter, setter


def _texture_pair(stem: str, doc: str):
    """A guarded pair over one texture reference (a Texture2D or None), ALLOW_TEXTURE_READ/WRITE."""
    attr = "_" + stem
    jget, jset = camel_name("get_" + stem), camel_name("set_" + stem)

    def getter(self):
        self._check_cap(self.ALLOW_TEXTURE_READ, jget)
        return getattr(self, attr)

    def setter(self, texture):
        self._check_cap(self.ALLOW_TEXTURE_WRITE, jset)
        self._put_texture(stem, texture, jset)
        self._changed()

    getter = named(getter, "get_" + stem, f"The {doc} (a Texture2D), or None.\n\nReturns\n-------\n"
                   "Texture2D or None" + raises_doc("ALLOW_TEXTURE_READ"))  # fmt: skip
    setter = named(
        setter,
        "set_" + stem,
        f"Set the {doc}: a Texture2D, or None for none.\n\nA live PBRMaterial takes the new texture live and "
        "lets the old one go.\n\nParameters\n----------\ntexture : Texture2D or None"
        + raises_doc("ALLOW_TEXTURE_WRITE")
        + "\nTypeError\n    If ``texture`` is not a Texture2D or None.",
    )
    return getter, setter


class PBRMaterial(NodeComponent):
    """A glTF 2.0 metallic-roughness material; a scenegraph extension, **not a Java3D class**.

    Set with ``Appearance.set_pbr_material(m)``: a Shape3D whose Appearance has one is drawn with
    pyrender's physically based shader instead of Java3D's fixed-function lighting (the Appearance's
    Material, texture and transparency slots are then not used).  The fields carry glTF's meaning
    (``pbrMetallicRoughness`` and the material's own fields):

    * ``base_color`` (r, g, b, a) in [0, 1]; a 3-sequence gets alpha 1.  ``metallic``, ``roughness``
      in [0, 1].  ``emissive`` (r, g, b), each >= 0.
    * ``alpha_mode`` "OPAQUE" (alpha ignored), "MASK" (fragments with alpha < ``alpha_cutoff`` are
      dropped) or "BLEND" (alpha blended); ``alpha_cutoff`` >= 0.  ``double_sided`` draws back faces.
    * the textures are :class:`~scenegraph.Texture2D` objects or None: ``base_color_texture``
      (sRGB colour times ``base_color``), ``metallic_roughness_texture`` (B = metallic, G =
      roughness), ``normal_texture`` (tangent-space normals, scaled by ``normal_scale``),
      ``occlusion_texture`` (R, weighted by ``occlusion_strength`` in [0, 1]) and
      ``emissive_texture``.  Each texture's boundary modes and filters become its sampler; the
      textures go live with the material.

    Every accessor has a camelCase twin (``getBaseColor``...) and each field is a property.  Factor,
    mode and flag accessors are guarded by ``ALLOW_COMPONENT_READ`` / ``ALLOW_COMPONENT_WRITE``, the
    texture accessors by ``ALLOW_TEXTURE_READ`` / ``ALLOW_TEXTURE_WRITE`` (READ bits set by default,
    as for every Java3D component).  Getters return tuples (not a filled ``Color4f``).
    """

    ALLOW_COMPONENT_READ = 0
    ALLOW_COMPONENT_WRITE = 1
    ALLOW_TEXTURE_READ = 2
    ALLOW_TEXTURE_WRITE = 3
    OPAQUE = "OPAQUE"
    MASK = "MASK"
    BLEND = "BLEND"
    _READ_CAPS = (ALLOW_COMPONENT_READ, ALLOW_TEXTURE_READ)

    def __init__(
        self,
        base_color=(1.0, 1.0, 1.0, 1.0),
        metallic=1.0,
        roughness=1.0,
        emissive=(0.0, 0.0, 0.0),
        alpha_mode="OPAQUE",
        alpha_cutoff=0.5,
        double_sided=False,
        base_color_texture=None,
        metallic_roughness_texture=None,
        normal_texture=None,
        normal_scale=1.0,
        occlusion_texture=None,
        occlusion_strength=1.0,
        emissive_texture=None,
    ) -> None:
        super().__init__()
        for stem in _TEXTURES:
            setattr(self, "_" + stem, None)
        self.set_base_color(base_color)
        self.set_metallic(metallic)
        self.set_roughness(roughness)
        self.set_emissive(emissive)
        self.set_alpha_mode(alpha_mode)
        self.set_alpha_cutoff(alpha_cutoff)
        self.set_double_sided(double_sided)
        self.set_normal_scale(normal_scale)
        self.set_occlusion_strength(occlusion_strength)
        textures = (base_color_texture, metallic_roughness_texture, normal_texture, occlusion_texture,
                    emissive_texture)  # fmt: skip
        for stem, texture in zip(_TEXTURES, textures):
            self._put_texture(stem, texture, "PBRMaterial()")

    def _live_refs(self):
        return tuple(getattr(self, "_" + stem) for stem in _TEXTURES)

    def _put_texture(self, stem: str, texture, what: str) -> None:
        if texture is not None and not isinstance(texture, Texture2D):
            raise TypeError(
                f"{describe(self)}: {what}: {stem} must be a Texture2D or None, got {type(texture).__name__}"
            )
        old = getattr(self, "_" + stem)
        setattr(self, "_" + stem, texture)
        self._swap_ref(old, texture)

    # -- cloneTree ------------------------------------------------------------
    def _duplicate_attributes(self, original, force_duplicate) -> None:
        """The textures are shared or copied by the cloneTree rules."""
        super()._duplicate_attributes(original, force_duplicate)
        for stem in _TEXTURES:
            setattr(self, "_" + stem, get_node_component(getattr(original, "_" + stem), force_duplicate))

    def _duplicate_child(self) -> bool:
        return self._duplicate_on_clone_tree or any(
            part is not None and part._duplicate_child() for part in self._live_refs()
        )

    get_base_color, set_base_color = _pair(
        "base_color", "COMPONENT", _color(4, 1.0, "(r, g, b) or (r, g, b, a), each in [0, 1]"),
        "the base colour factor (glTF baseColorFactor), RGBA",
    )  # fmt: skip
    get_metallic, set_metallic = _pair(
        "metallic", "COMPONENT", _factor(doc="in [0, 1]"), "the metalness factor (glTF metallicFactor)"
    )
    get_roughness, set_roughness = _pair(
        "roughness", "COMPONENT", _factor(doc="in [0, 1]"), "the roughness factor (glTF roughnessFactor)"
    )
    get_emissive, set_emissive = _pair(
        "emissive", "COMPONENT", _color(3, None, "(r, g, b), each >= 0"),
        "the emitted colour (glTF emissiveFactor), RGB",
    )  # fmt: skip
    get_alpha_mode, set_alpha_mode = _pair(
        "alpha_mode", "COMPONENT", _alpha_mode, "how alpha is used (glTF alphaMode)"
    )
    get_alpha_cutoff, set_alpha_cutoff = _pair(
        "alpha_cutoff", "COMPONENT", _factor(0.0, float("inf"), ">= 0"),
        'the alpha below which "MASK" drops a fragment (glTF alphaCutoff)',
    )  # fmt: skip
    get_double_sided, set_double_sided = _pair(
        "double_sided", "COMPONENT", _boolean, "whether back faces are drawn (glTF doubleSided)"
    )
    get_normal_scale, set_normal_scale = _pair(
        "normal_scale", "COMPONENT", _finite, "the scale of the normal texture's X and Y (glTF normalTexture.scale)"
    )
    get_occlusion_strength, set_occlusion_strength = _pair(
        "occlusion_strength", "COMPONENT", _factor(doc="in [0, 1]"),
        "how much the occlusion texture darkens (glTF occlusionTexture.strength)",
    )  # fmt: skip

    get_base_color_texture, set_base_color_texture = _texture_pair(
        "base_color_texture", "base colour texture (glTF baseColorTexture)"
    )
    get_metallic_roughness_texture, set_metallic_roughness_texture = _texture_pair(
        "metallic_roughness_texture", "metallic-roughness texture (glTF metallicRoughnessTexture)"
    )
    get_normal_texture, set_normal_texture = _texture_pair("normal_texture", "normal map (glTF normalTexture)")
    get_occlusion_texture, set_occlusion_texture = _texture_pair(
        "occlusion_texture", "ambient occlusion texture (glTF occlusionTexture)"
    )
    get_emissive_texture, set_emissive_texture = _texture_pair(
        "emissive_texture", "emissive texture (glTF emissiveTexture)"
    )

    base_color = java_property("get_base_color", "set_base_color")
    metallic = java_property("get_metallic", "set_metallic")
    roughness = java_property("get_roughness", "set_roughness")
    emissive = java_property("get_emissive", "set_emissive")
    alpha_mode = java_property("get_alpha_mode", "set_alpha_mode")
    alpha_cutoff = java_property("get_alpha_cutoff", "set_alpha_cutoff")
    double_sided = java_property("get_double_sided", "set_double_sided")
    normal_scale = java_property("get_normal_scale", "set_normal_scale")
    occlusion_strength = java_property("get_occlusion_strength", "set_occlusion_strength")
    base_color_texture = java_property("get_base_color_texture", "set_base_color_texture")
    metallic_roughness_texture = java_property("get_metallic_roughness_texture", "set_metallic_roughness_texture")
    normal_texture = java_property("get_normal_texture", "set_normal_texture")
    occlusion_texture = java_property("get_occlusion_texture", "set_occlusion_texture")
    emissive_texture = java_property("get_emissive_texture", "set_emissive_texture")

    # -- the render contract (scenegraph.render.extract) ----------------------------------------
    @python_only
    def render_data(self) -> dict:
        """The material as drawn, for the renderer, read without capability checks.

        ``base_color`` (4 floats), ``metallic``, ``roughness``, ``emissive`` (3 floats), ``alpha_mode``,
        ``alpha_cutoff``, ``double_sided``, ``normal_scale``, ``occlusion_strength`` and the five
        textures (each a Texture2D or None).
        """
        data = {stem: getattr(self, "_" + stem) for stem in (
            "base_color", "metallic", "roughness", "emissive", "alpha_mode", "alpha_cutoff", "double_sided",
            "normal_scale", "occlusion_strength")}  # fmt: skip
        data.update({stem: getattr(self, "_" + stem) for stem in _TEXTURES})
        return data
