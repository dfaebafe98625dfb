#version 330 core
// A full-screen triangle (no vertex buffers): the Background image is drawn behind everything.
void main()
{
    vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
    gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}
