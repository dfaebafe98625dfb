#version 330 core
// Java3D's fixed-function pipeline, per fragment: colour sum (primary + separate specular), fog from
// the planar eye-space depth, screen-door stipple, alpha test.  No gamma.  See j3d.vert for the defines.

#ifdef J3D_FLAT
#define J3D_INTERP flat
#else
#define J3D_INTERP smooth
#endif

in float v_eye_depth;
J3D_INTERP in vec4 v_color;
#ifdef J3D_LIT
J3D_INTERP in vec3 v_specular;
#ifdef J3D_TWO_SIDED
J3D_INTERP in vec4 v_color_back;
J3D_INTERP in vec3 v_specular_back;
#endif
#else
uniform vec4 base_color;            // unlit colour (ColoringAttributes or white), alpha = 1 - transparency
#endif

uniform int fog_mode;               // 0 none, 1 LinearFog, 2 ExponentialFog
uniform vec3 fog_color;
uniform vec3 fog_params;            // front, back, density (world units)
uniform int alpha_function;         // RenderingAttributes test: 0 ALWAYS ... 7 GREATER_OR_EQUAL
uniform float alpha_value;
uniform int screen_door;            // -1: off; else the number (0..16) of 16 pixels of a 4x4 cell drawn

out vec4 frag_color;

const int BAYER[16] = int[16](0, 8, 2, 10, 12, 4, 14, 6, 3, 11, 1, 9, 15, 7, 13, 5);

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
#ifdef J3D_LIT
    vec4 c = v_color;
    vec3 s = v_specular;
#ifdef J3D_TWO_SIDED
    if (!gl_FrontFacing) {
        c = v_color_back;
        s = v_specular_back;
    }
#endif
    c = vec4(clamp(c.rgb + s, 0.0, 1.0), c.a);
#else
    vec4 c = clamp(base_color * v_color, 0.0, 1.0);
#endif
    if (screen_door >= 0) {
        ivec2 p = ivec2(gl_FragCoord.xy) & 3;
        if (BAYER[p.y * 4 + p.x] >= screen_door) discard;
    }
    if (alpha_function != 0 && !passes(alpha_function, c.a, alpha_value)) discard;
    if (fog_mode != 0) {
        float f = fog_mode == 1 ? (fog_params.y - v_eye_depth) / (fog_params.y - fog_params.x)
                                : exp(-fog_params.z * v_eye_depth);
        c.rgb = mix(fog_color, c.rgb, clamp(f, 0.0, 1.0));
    }
    frag_color = c;
}
