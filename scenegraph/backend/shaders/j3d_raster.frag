#version 330 core
// Java3D Raster: one image texel per window pixel, nearest (Canvas3D.textureFill, JoglPipeline.textureFillRaster:
// the texel modulated by (1, 1, 1, alpha), alpha = 1 - transparency); in mode 1 one DepthComponent value per
// window pixel as the fragment's depth (JoglPipeline.executeRasterDepth's glDrawPixels, colour writes off).
uniform sampler2D image;    // the whole image (mode 1: the window depths, in .r), row 0 = its stored top row
uniform int mode;           // 0 colour, 1 depth
uniform vec2 origin;        // the drawn part's upper-left corner, GL window coordinates (x right, y up)
uniform ivec4 src;          // the texels drawn: columns src.x .. src.z - 1, stored rows src.y .. src.w - 1
uniform int y_up;           // ImageComponent yUp: rows taken bottom row first
uniform float alpha;
uniform int alpha_function; // RenderingAttributes test: 0 ALWAYS ... 7 GREATER_OR_EQUAL
uniform float alpha_value;

out vec4 frag_color;

bool passes(int f, float a, float ref)
{
    if (f == 1) return false;
    if (f == 2) return a == ref;
    if (f == 3) return a != ref;
    if (f == 4) return a < ref;
    if (f == 5) return a <= ref;
    if (f == 6) return a > ref;
    if (f == 7) return a >= ref;
    return true;
}

void main()
{
    int across = int(floor(gl_FragCoord.x - origin.x));
    int down = int(floor(origin.y - gl_FragCoord.y));
    int col = clamp(src.x + across, src.x, src.z - 1);
    int row = clamp(y_up != 0 ? src.w - 1 - down : src.y + down, src.y, src.w - 1);
    if (mode == 1) {
        gl_FragDepth = clamp(texelFetch(image, ivec2(col, row), 0).r, 0.0, 1.0);
        frag_color = vec4(0.0);
        return;
    }
    gl_FragDepth = gl_FragCoord.z;
    vec4 c = texelFetch(image, ivec2(col, row), 0) * vec4(1.0, 1.0, 1.0, alpha);
    if (!passes(alpha_function, c.a, alpha_value)) discard;
    frag_color = c;
}
