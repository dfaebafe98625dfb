#version 330 core
// Java3D's fixed-function pipeline, per fragment: texture environment (J3D_TEXTURE) on the primary colour,
// colour sum (+ separate specular, added after texturing), fog from the planar eye-space depth,
// screen-door stipple, alpha test.  No gamma.  See j3d.vert for the defines; this stage's own: the fog
// (J3D_LINEAR_FOG or J3D_EXPONENTIAL_FOG; neither: none), J3D_ALPHA_TEST (RenderingAttributes' alpha
// test is not ALWAYS), J3D_SCREEN_DOOR (a screen-door transparency pattern).
//
// Texture environment (GL 1.x, table 3.22/3.23; Cf, Af the fragment colour, Ct, At the texel, Cc, Ac
// the blend colour), by texture format as OpenGL stores it (texels arrive expanded to RGBA: L -> (L,L,L,1),
// I -> (I,I,I,I), ALPHA -> (1,1,1,A); RGB and LUMINANCE have no alpha, At = 1):
//   REPLACE   C = Ct (ALPHA: Cf),                  A = At (RGB, LUMINANCE: Af)
//   MODULATE  C = Cf Ct,                           A = Af At
//   DECAL     C = Cf (1 - At) + Ct At,             A = Af
//   BLEND     C = Cf (1 - Ct) + Cc Ct (ALPHA: Cf), A = Af At (INTENSITY: Af (1 - At) + Ac At)
//   COMBINE   GL_COMBINE with the TextureAttributes sources, operands, functions and scales (unit 0:
//             PREVIOUS_TEXTURE_UNIT_STATE = the fragment colour).
// Multitexturing (J3D_UNITS; see j3d.vert): the enabled units in order (J3D_UNIT_ENVS: J3D_ENV(i) each),
// each one's environment as above on the colour the unit before it made (unit 0: the fragment colour; a
// unit that is off passes it on), COMBINE's PREVIOUS_TEXTURE_UNIT_STATE that colour and OBJECT_COLOR the
// fragment's primary colour (GL_PRIMARY_COLOR), CONSTANT_COLOR the unit's own blend colour.
// Texture.CLAMP (GL_CLAMP, absent from the core profile) clamps the coordinate to [0, 1] before a
// CLAMP_TO_BORDER (or, point-sampled, CLAMP_TO_EDGE) lookup, level of detail from the unclamped coordinate.
// Texture targets: unit 0 is a sampler2D unless J3D_SAMPLER_CUBE (a TextureCubeMap: samplerCube, looked
// up by the direction (s, t, r), q ignored as GL does) or J3D_SAMPLER_3D (a Texture3D: sampler3D at
// (s, t, r) / q, R clamped as S and T for CLAMP); multitexture units that are cube maps or 3D textures
// have a sampler of their own (J3D_UNIT_SAMPLERS declares them, J3D_ENV_S(i, sampler) applies them).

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

#ifdef J3D_TEXTURE
smooth in vec4 v_texcoord;          // (s, t, r, q)
#ifdef J3D_SAMPLER_CUBE
uniform samplerCube tex;            // texture unit 0: a TextureCubeMap
#else
#ifdef J3D_SAMPLER_3D
uniform sampler3D tex;              // texture unit 0: a Texture3D
uniform int tex_clamp_r;            // 1 where the boundary mode r is CLAMP
#else
uniform sampler2D tex;              // texture unit 0
#endif
#endif
uniform int tex_mode;               // TextureAttributes: 2 MODULATE, 3 DECAL, 4 BLEND, 5 REPLACE, 6 COMBINE
uniform int tex_format;             // Texture: 1 INTENSITY, 2 LUMINANCE, 3 ALPHA, 4 LUMINANCE_ALPHA, 5 RGB, 6 RGBA
uniform vec4 tex_blend_color;       // GL_TEXTURE_ENV_COLOR
uniform ivec2 tex_clamp;            // 1 where the boundary mode (s, t) is CLAMP
uniform ivec4 combine_mode;         // COMBINE: rgb mode, alpha mode, rgb scale, alpha scale
uniform ivec3 combine_rgb_src;      // COMBINE_OBJECT_COLOR 0, _TEXTURE_COLOR 1, _CONSTANT_COLOR 2, _PREVIOUS 3
uniform ivec3 combine_rgb_op;       // COMBINE_SRC_COLOR 0, ONE_MINUS_SRC_COLOR 1, SRC_ALPHA 2, ONE_MINUS_SRC_ALPHA 3
uniform ivec3 combine_alpha_src;
uniform ivec3 combine_alpha_op;

vec4 texel()
{
    vec4 t;
#ifdef J3D_SAMPLER_CUBE
    t = texture(tex, v_texcoord.xyz);
#else
#ifdef J3D_SAMPLER_3D
    if (tex_clamp.x != 0 || tex_clamp.y != 0 || tex_clamp_r != 0) {
        vec3 str = v_texcoord.xyz / v_texcoord.w;
        vec3 c = vec3(tex_clamp.x != 0 ? clamp(str.x, 0.0, 1.0) : str.x,
                      tex_clamp.y != 0 ? clamp(str.y, 0.0, 1.0) : str.y,
                      tex_clamp_r != 0 ? clamp(str.z, 0.0, 1.0) : str.z);
        t = textureGrad(tex, c, dFdx(str), dFdy(str));
    } else {
        t = textureProj(tex, v_texcoord);
    }
#else
    if (tex_clamp.x != 0 || tex_clamp.y != 0) {
        vec2 st = v_texcoord.xy / v_texcoord.w;
        vec2 c = vec2(tex_clamp.x != 0 ? clamp(st.x, 0.0, 1.0) : st.x,
                      tex_clamp.y != 0 ? clamp(st.y, 0.0, 1.0) : st.y);
        t = textureGrad(tex, c, dFdx(st), dFdy(st));
    } else {
        t = textureProj(tex, v_texcoord);
    }
#endif
#endif
    if (tex_format == 2 || tex_format == 5) t.a = 1.0;
    return t;
}

vec4 combine_source(int src, vec4 cf, vec4 ct)
{
    if (src == 1) return ct;
    if (src == 2) return tex_blend_color;
    return cf;  // OBJECT_COLOR, and PREVIOUS_TEXTURE_UNIT_STATE on unit 0
}

vec3 combine_rgb_arg(int i, vec4 cf, vec4 ct)
{
    vec4 s = combine_source(combine_rgb_src[i], cf, ct);
    int op = combine_rgb_op[i];
    if (op == 1) return 1.0 - s.rgb;
    if (op == 2) return vec3(s.a);
    if (op == 3) return vec3(1.0 - s.a);
    return s.rgb;
}

float combine_alpha_arg(int i, vec4 cf, vec4 ct)
{
    float a = combine_source(combine_alpha_src[i], cf, ct).a;
    return combine_alpha_op[i] == 3 ? 1.0 - a : a;  // GL takes only SRC_ALPHA / ONE_MINUS_SRC_ALPHA here
}

vec4 texture_environment(vec4 cf)
{
    vec4 ct = texel();
    bool alpha_texel = tex_format == 1 || tex_format == 3 || tex_format == 4 || tex_format == 6;
    if (tex_mode == 5) return vec4(tex_format == 3 ? cf.rgb : ct.rgb, alpha_texel ? ct.a : cf.a);
    if (tex_mode == 2) return cf * ct;
    if (tex_mode == 3) return vec4(cf.rgb * (1.0 - ct.a) + ct.rgb * ct.a, cf.a);
    if (tex_mode == 4) {
        vec3 c = tex_format == 3 ? cf.rgb : cf.rgb * (1.0 - ct.rgb) + tex_blend_color.rgb * ct.rgb;
        float a = tex_format == 1 ? cf.a * (1.0 - ct.a) + tex_blend_color.a * ct.a : cf.a * ct.a;
        return vec4(c, a);
    }
    // COMBINE
    vec3 r0 = combine_rgb_arg(0, cf, ct), r1 = combine_rgb_arg(1, cf, ct), r2 = combine_rgb_arg(2, cf, ct);
    float a0 = combine_alpha_arg(0, cf, ct), a1 = combine_alpha_arg(1, cf, ct), a2 = combine_alpha_arg(2, cf, ct);
    int m = combine_mode.x;
    vec3 rgb = m == 0 ? r0 : m == 1 ? r0 * r1 : m == 2 ? r0 + r1 : m == 3 ? r0 + r1 - 0.5
             : m == 4 ? r0 - r1 : m == 5 ? r0 * r2 + r1 * (1.0 - r2)
             : vec3(4.0 * dot(r0 - 0.5, r1 - 0.5));
    int n = combine_mode.y;
    float alpha = n == 1 ? a0 * a1 : n == 2 ? a0 + a1 : n == 3 ? a0 + a1 - 0.5 : n == 4 ? a0 - a1
                : n == 5 ? a0 * a2 + a1 * (1.0 - a2) : a0;  // REPLACE, and DOT3 without an RGB DOT3
    if (m == 6 && n == 6) alpha = rgb.r;  // DOT3_RGBA
    return clamp(vec4(rgb * float(combine_mode.z), alpha * float(combine_mode.w)), 0.0, 1.0);
}
#endif

#ifdef J3D_UNITS
smooth in vec4 v_unit_tc[J3D_UNITS];
uniform sampler2D unit_tex[J3D_UNITS];  // unit i on texture unit i
uniform int unit_mode[J3D_UNITS];
uniform int unit_format[J3D_UNITS];
uniform vec4 unit_blend_color[J3D_UNITS];
uniform ivec2 unit_clamp[J3D_UNITS];
uniform int unit_clamp_r[J3D_UNITS];    // a Texture3D unit: 1 where the boundary mode r is CLAMP
J3D_UNIT_SAMPLERS
uniform ivec4 unit_combine_mode[J3D_UNITS];
uniform ivec3 unit_combine_rgb_src[J3D_UNITS];
uniform ivec3 unit_combine_rgb_op[J3D_UNITS];
uniform ivec3 unit_combine_alpha_src[J3D_UNITS];
uniform ivec3 unit_combine_alpha_op[J3D_UNITS];

vec4 unit_texel(int i, sampler2D s, vec4 tc)
{
    vec4 t;
    ivec2 cl = unit_clamp[i];
    if (cl.x != 0 || cl.y != 0) {
        vec2 st = tc.xy / tc.w;
        vec2 c = vec2(cl.x != 0 ? clamp(st.x, 0.0, 1.0) : st.x, cl.y != 0 ? clamp(st.y, 0.0, 1.0) : st.y);
        t = textureGrad(s, c, dFdx(st), dFdy(st));
    } else {
        t = textureProj(s, tc);
    }
    int f = unit_format[i];
    if (f == 2 || f == 5) t.a = 1.0;
    return t;
}

vec4 unit_texel(int i, samplerCube s, vec4 tc)
{
    vec4 t = texture(s, tc.xyz);
    int f = unit_format[i];
    if (f == 2 || f == 5) t.a = 1.0;
    return t;
}

vec4 unit_texel(int i, sampler3D s, vec4 tc)
{
    vec4 t;
    ivec2 cl = unit_clamp[i];
    int cr = unit_clamp_r[i];
    if (cl.x != 0 || cl.y != 0 || cr != 0) {
        vec3 str = tc.xyz / tc.w;
        vec3 c = vec3(cl.x != 0 ? clamp(str.x, 0.0, 1.0) : str.x, cl.y != 0 ? clamp(str.y, 0.0, 1.0) : str.y,
                      cr != 0 ? clamp(str.z, 0.0, 1.0) : str.z);
        t = textureGrad(s, c, dFdx(str), dFdy(str));
    } else {
        t = textureProj(s, tc);
    }
    int f = unit_format[i];
    if (f == 2 || f == 5) t.a = 1.0;
    return t;
}

vec4 unit_source(int i, int src, vec4 cf, vec4 ct, vec4 primary)
{
    if (src == 1) return ct;
    if (src == 2) return unit_blend_color[i];
    if (src == 3) return cf;  // PREVIOUS_TEXTURE_UNIT_STATE
    return primary;           // OBJECT_COLOR
}

vec3 unit_rgb_arg(int i, int k, vec4 cf, vec4 ct, vec4 primary)
{
    vec4 s = unit_source(i, unit_combine_rgb_src[i][k], cf, ct, primary);
    int op = unit_combine_rgb_op[i][k];
    if (op == 1) return 1.0 - s.rgb;
    if (op == 2) return vec3(s.a);
    if (op == 3) return vec3(1.0 - s.a);
    return s.rgb;
}

float unit_alpha_arg(int i, int k, vec4 cf, vec4 ct, vec4 primary)
{
    float a = unit_source(i, unit_combine_alpha_src[i][k], cf, ct, primary).a;
    return unit_combine_alpha_op[i][k] == 3 ? 1.0 - a : a;
}

vec4 unit_environment(int i, vec4 ct, vec4 cf, vec4 primary)
{
    int f = unit_format[i];
    int mode = unit_mode[i];
    bool alpha_texel = f == 1 || f == 3 || f == 4 || f == 6;
    vec4 cc = unit_blend_color[i];
    if (mode == 5) return vec4(f == 3 ? cf.rgb : ct.rgb, alpha_texel ? ct.a : cf.a);
    if (mode == 2) return cf * ct;
    if (mode == 3) return vec4(cf.rgb * (1.0 - ct.a) + ct.rgb * ct.a, cf.a);
    if (mode == 4) {
        vec3 c = f == 3 ? cf.rgb : cf.rgb * (1.0 - ct.rgb) + cc.rgb * ct.rgb;
        float a = f == 1 ? cf.a * (1.0 - ct.a) + cc.a * ct.a : cf.a * ct.a;
        return vec4(c, a);
    }
    vec3 r0 = unit_rgb_arg(i, 0, cf, ct, primary), r1 = unit_rgb_arg(i, 1, cf, ct, primary);
    vec3 r2 = unit_rgb_arg(i, 2, cf, ct, primary);
    float a0 = unit_alpha_arg(i, 0, cf, ct, primary), a1 = unit_alpha_arg(i, 1, cf, ct, primary);
    float a2 = unit_alpha_arg(i, 2, cf, ct, primary);
    ivec4 cm = unit_combine_mode[i];
    int m = cm.x;
    vec3 rgb = m == 0 ? r0 : m == 1 ? r0 * r1 : m == 2 ? r0 + r1 : m == 3 ? r0 + r1 - 0.5
             : m == 4 ? r0 - r1 : m == 5 ? r0 * r2 + r1 * (1.0 - r2)
             : vec3(4.0 * dot(r0 - 0.5, r1 - 0.5));
    int n = cm.y;
    float alpha = n == 1 ? a0 * a1 : n == 2 ? a0 + a1 : n == 3 ? a0 + a1 - 0.5 : n == 4 ? a0 - a1
                : n == 5 ? a0 * a2 + a1 * (1.0 - a2) : a0;
    if (m == 6 && n == 6) alpha = rgb.r;
    return clamp(vec4(rgb * float(cm.z), alpha * float(cm.w)), 0.0, 1.0);
}

#define J3D_ENV(i) c = unit_environment(i, unit_texel(i, unit_tex[i], v_unit_tc[i]), c, primary);
#define J3D_ENV_S(i, s) c = unit_environment(i, unit_texel(i, s, v_unit_tc[i]), c, primary);

vec4 unit_textures(vec4 primary)
{
    vec4 c = primary;
    J3D_UNIT_ENVS
    return c;
}
#endif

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
#ifdef J3D_TEXTURE
    c = texture_environment(c);
#endif
#ifdef J3D_UNITS
    c = unit_textures(c);
#endif
    c = vec4(clamp(c.rgb + s, 0.0, 1.0), c.a);
#else
    vec4 c = clamp(base_color * v_color, 0.0, 1.0);
#ifdef J3D_TEXTURE
    c = texture_environment(c);
#endif
#ifdef J3D_UNITS
    c = unit_textures(c);
#endif
#endif
#ifdef J3D_SCREEN_DOOR
    ivec2 p = ivec2(gl_FragCoord.xy) & 3;
    if (BAYER[p.y * 4 + p.x] >= screen_door) discard;
#endif
#ifdef J3D_ALPHA_TEST
    if (!passes(alpha_function, c.a, alpha_value)) discard;
#endif
#ifdef J3D_LINEAR_FOG
    float f = (fog_params.y - v_eye_depth) / (fog_params.y - fog_params.x);
    c.rgb = mix(fog_color, c.rgb, clamp(f, 0.0, 1.0));
#endif
#ifdef J3D_EXPONENTIAL_FOG
    float f = exp(-fog_params.z * v_eye_depth);
    c.rgb = mix(fog_color, c.rgb, clamp(f, 0.0, 1.0));
#endif
    frag_color = c;
}
