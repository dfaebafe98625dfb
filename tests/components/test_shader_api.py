"""Java3D's shader node components: constants, constructors, capabilities and exceptions."""

from __future__ import annotations

import pytest

from scenegraph import BranchGroup, Color3f, Shape3D
from scenegraph.components.appearance import (
    Appearance,
    GLSLShaderProgram,
    Shader,
    ShaderAppearance,
    ShaderAttributeArray,
    ShaderAttributeBinding,
    ShaderAttributeSet,
    ShaderAttributeValue,
    ShaderProgram,
    SourceCodeShader,
)
from scenegraph.exceptions import CapabilityNotSetException, IllegalArgumentException, RestrictedAccessException
from scenegraph.math import Matrix4f
from scenegraph.render.extract import resolve_appearance


def test_constants_and_capability_bits_are_java3ds():
    assert (Shader.SHADING_LANGUAGE_GLSL, Shader.SHADING_LANGUAGE_CG) == (1, 2)
    assert (Shader.SHADER_TYPE_VERTEX, Shader.SHADER_TYPE_FRAGMENT) == (1, 2)
    assert (ShaderProgram.ALLOW_SHADERS_READ, ShaderProgram.ALLOW_NAMES_READ) == (0, 1)
    assert (ShaderAppearance.ALLOW_SHADER_PROGRAM_READ, ShaderAppearance.ALLOW_SHADER_ATTRIBUTE_SET_WRITE) == (22, 25)
    assert (ShaderAttributeSet.ALLOW_ATTRIBUTES_READ, ShaderAttributeSet.ALLOW_ATTRIBUTES_WRITE) == (0, 1)
    assert (ShaderAttributeValue.ALLOW_VALUE_READ, ShaderAttributeValue.ALLOW_VALUE_WRITE) == (0, 1)
    assert issubclass(ShaderAppearance, Appearance)


def test_constructors_and_abstract_classes():
    shader = SourceCodeShader(Shader.SHADING_LANGUAGE_GLSL, Shader.SHADER_TYPE_VERTEX, "void main() {}")
    assert shader.getShaderSource() == "void main() {}" and shader.getShaderType() == 1
    with pytest.raises(TypeError):
        SourceCodeShader(1, 1, None)
    with pytest.raises(IllegalArgumentException):
        SourceCodeShader(3, 1, "")
    for abstract in (Shader, ShaderProgram):
        with pytest.raises(TypeError):
            abstract() if abstract is ShaderProgram else abstract(1, 1)
    with pytest.raises(NotImplementedError, match="not supported"):
        ShaderAttributeBinding("a", "b")


def test_program_setters_are_restricted_once_live_and_check_the_language():
    program = GLSLShaderProgram()
    with pytest.raises(IllegalArgumentException):
        program.setShaders([SourceCodeShader(Shader.SHADING_LANGUAGE_CG, 1, "")])
    with pytest.raises(TypeError):
        program.setVertexAttrNames(["a", None])
    program.setShaders([SourceCodeShader(1, 1, "v"), SourceCodeShader(1, 2, "f")])
    program.setShaderAttrNames(["tint"])
    app = ShaderAppearance()
    app.setShaderProgram(program)
    root = BranchGroup()
    root.addChild(Shape3D(None, app))
    root.compile()
    with pytest.raises(RestrictedAccessException):
        program.setShaders(None)
    assert len(program.getShaders()) == 2 and program.getShaderAttrNames() == ["tint"]
    program_bits = GLSLShaderProgram()
    program_bits.clearCapability(GLSLShaderProgram.ALLOW_SHADERS_READ)
    app2 = ShaderAppearance()
    app2.setShaderProgram(program_bits)
    other = BranchGroup()
    other.addChild(Shape3D(None, app2))
    other.compile()
    with pytest.raises(CapabilityNotSetException):
        program_bits.getShaders()
    with pytest.raises(CapabilityNotSetException):
        app2.setShaderProgram(None)
    assert app2.getShaderProgram() is program_bits  # read bit set by default


def test_attribute_set_put_get_remove_and_values():
    values = ShaderAttributeSet()
    tint = ShaderAttributeValue("tint", Color3f(1, 0, 0))
    values.put(tint)
    values.put(ShaderAttributeArray("weights", [1.0, 2.0]))
    values.put(ShaderAttributeValue("tint", 3))  # replaces by name
    assert values.size() == 2 and values.get("tint").getValue() == 3
    values.remove(tint)  # not the one in the set: nothing happens
    assert values.size() == 2
    values.remove("tint")
    assert values.get("tint") is None and [a.getAttributeName() for a in values.getAll()] == ["weights"]
    values.clear()
    assert values.size() == 0
    with pytest.raises(TypeError):
        values.put(None)
    with pytest.raises(TypeError):
        ShaderAttributeValue("x", "text")
    with pytest.raises(TypeError):
        ShaderAttributeArray("x", [1.0, 2])
    value = ShaderAttributeValue("m", Matrix4f())
    assert value.getValueClass() is Matrix4f
    with pytest.raises(TypeError):
        value.setValue(1.0)
    array = ShaderAttributeArray("a", [1, 2, 3])
    array.setValue(1, 7)
    assert array.getValue() == [1, 7, 3] and array.length() == 3
    with pytest.raises(IndexError):
        array.setValue(3, 1)


def test_live_attribute_values_need_their_capabilities():
    value = ShaderAttributeValue("tint", 1.0)
    values = ShaderAttributeSet()
    values.put(value)
    app = ShaderAppearance()
    app.setShaderAttributeSet(values)
    root = BranchGroup()
    root.addChild(Shape3D(None, app))
    root.compile()
    assert value.getValue() == 1.0
    with pytest.raises(CapabilityNotSetException):
        value.setValue(2.0)
    with pytest.raises(CapabilityNotSetException):
        values.put(ShaderAttributeValue("other", 1))


def test_resolved_appearance_carries_the_program_as_plain_data():
    program = GLSLShaderProgram()
    program.setShaders([SourceCodeShader(1, 1, "vs"), SourceCodeShader(1, 2, "fs")])
    program.setVertexAttrNames(["weight"])
    values = ShaderAttributeSet()
    values.put(ShaderAttributeValue("tint", Color3f(0, 1, 0)))
    values.put(ShaderAttributeArray("w", [0.5, 0.25]))
    app = ShaderAppearance(shader_program=program, shader_attribute_set=values)
    data = resolve_appearance(app).shader
    assert [(t, s) for t, s, _label in data.shaders] == [(1, "vs"), (2, "fs")]
    assert data.vertex_attr_names == ("weight",)
    assert data.uniforms == (("tint", "vec3", 1, (0.0, 1.0, 0.0)), ("w", "float", 2, (0.5, 0.25)))
    assert resolve_appearance(ShaderAppearance()).shader is None
    hash(resolve_appearance(app))  # plain, hashable data


def test_clone_copies_the_program_but_not_the_attribute_set_as_java3d():
    app = ShaderAppearance(shader_program=GLSLShaderProgram(), shader_attribute_set=ShaderAttributeSet())
    copy = app.cloneNodeComponent(False)
    assert copy.getShaderProgram() is app.getShaderProgram() and copy.getShaderAttributeSet() is None
