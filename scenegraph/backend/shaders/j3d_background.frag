#version 330 core
// Java3D Background image: placed in window pixels from the top-left corner (Background.SCALE_*).
uniform sampler2D image;
uniform vec2 window;      // width, height in pixels
uniform vec4 rect;        // x, y (top-left corner, pixels from the window's top-left), width, height
uniform int repeat;       // SCALE_REPEAT: tile the image

out vec4 frag_color;

void main()
{
    vec2 p = vec2(gl_FragCoord.x, window.y - gl_FragCoord.y);
    vec2 uv = (p - rect.xy) / rect.zw;
    if (repeat != 0) {
        uv = fract(uv);
    } else if (any(lessThan(uv, vec2(0.0))) || any(greaterThanEqual(uv, vec2(1.0)))) {
        discard;
    }
    frag_color = vec4(texture(image, uv).rgb, 1.0);
}
