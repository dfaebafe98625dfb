#version 330 core
// Java3D Raster: a screen-aligned quad (no vertex buffers) at the raster's window place and depth.
uniform vec4 rect;    // x0, y0, x1, y1: the quad's corners in normalized device coordinates
uniform float depth;  // the raster position's normalized device z (constant over the image)

void main()
{
    vec2 c = vec2(float(gl_VertexID & 1), float((gl_VertexID >> 1) & 1));  // a triangle strip
    gl_Position = vec4(mix(rect.xy, rect.zw, c), depth, 1.0);
}
