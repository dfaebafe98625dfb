#version 330 core
// Java3D's fixed-function pipeline, per vertex (OpenGL 1.x lighting, the way Java3D sets it up):
//   C = E + A_m * scene_ambient + sum_i att_i * spot_i * (D_m * L_i * max(N.L, 0) + S_m * L_i * max(N.H, 0)^shininess)
// in eye space, non-local viewer (H = normalize(L + (0,0,1))), separate specular colour (the specular sum
// is kept apart and added after the primary colour is clamped), each colour clamped to [0, 1], no gamma.
// Defines (pyrender's ShaderProgramCache substitutes them as text: "#ifdef X" becomes "#if 1" or "#if 0",
// each X its value; so never "defined(X)"): NORMAL_LOC, COLOR_0_LOC, INST_M_LOC, INST_N_LOC,
// INST_R_LOC (vertex layout), J3D_LIT (lighting on), J3D_FLAT (SHADE_FLAT: colours not interpolated, GL's last vertex
// provokes), J3D_TWO_SIDED (two-sided lighting: back faces lit with the flipped normal),
// J3D_MAX_LIGHTS (size of the light arrays), J3D_LIGHTS (the light set, in order: J3D_D(0) J3D_P(1) ...;
// see shade), J3D_COLOR_TARGET (the Material colour target vertex colours replace, when they do),
// J3D_TEXTURE (texture unit 0 on), TEXCOORD_0_LOC / TEXCOORD_1_LOC (the geometry's (s, t) and (r, q)
// texture coordinates), J3D_MODEL_CLIP (a ModelClip's planes as clip distances, see model_clip).
// The draw loop makes one program per combination it meets, so a draw runs
// only the code its lights and appearance need.
// Texture coordinates (J3D_TEXTURE) as GL's fixed-function vertex stage makes them: the geometry's
// (s, t, r, q) - GL's current (0, 0, 0, 1) where it has none - with the coordinates TexCoordGeneration
// generates replaced (GL's texgen formulas: OBJECT_LINEAR plane . object position, EYE_LINEAR
// plane . eye position with the plane given in virtual-world coordinates as Java3D loads it (so plane .
// world position), SPHERE_MAP / NORMAL_MAP / REFLECTION_MAP from the eye-space position and normal),
// then multiplied by the texture transform (GL_TEXTURE matrix).  Interpolated perspective-correctly as
// a vec4; the fragment shader divides by q.
// Multitexturing (J3D_UNITS, instead of J3D_TEXTURE: a TextureUnitState array with a unit above 0 on):
// J3D_UNITS units (arrays of that size), each unit i made as unit 0 is above with its own texgen and
// texture transform (uniform arrays unit_*), from the texture coordinate set its texCoordSetMap entry
// names: J3D_UNIT_SOURCES lists the enabled units, J3D_TC(i, k) reading the vec4 attribute
// unit_coord[k] (J3D_UNIT_COORDS of them from location J3D_UNIT_COORD_LOC), J3D_TC0(i) none (GL's
// current (0, 0, 0, 1)).

layout(location = 0) in vec3 position;
#ifdef NORMAL_LOC
layout(location = NORMAL_LOC) in vec3 normal;
#endif
#ifdef COLOR_0_LOC
layout(location = COLOR_0_LOC) in vec4 color_0;
#endif
#ifdef TEXCOORD_0_LOC
layout(location = TEXCOORD_0_LOC) in vec2 texcoord_0;
#endif
#ifdef TEXCOORD_1_LOC
layout(location = TEXCOORD_1_LOC) in vec2 texcoord_1;
#endif
// Per instance (the draw loop's instance buffer, one row per drawn shape): the world matrix, the
// eye-space normal matrix (inverse transpose, with GL_RESCALE_NORMAL's factor) and whether normals are
// renormalised (GL_NORMALIZE, under a non-uniform scale).  Vertices go world = inst_m * p, eye = V * world,
// clip = P * eye: matrix-vector products only (no matrix product per vertex).
layout(location = INST_M_LOC) in mat4 inst_m;
layout(location = INST_N_LOC) in mat3 normal_matrix;
layout(location = INST_R_LOC) in float inst_renormalize;

uniform mat4 V;
uniform mat4 P;

#ifdef J3D_MODEL_CLIP
// ModelClip (J3D_MODEL_CLIP): its six planes in world coordinates, negated to OpenGL's sense (kept where
// dot(plane, world) >= 0; a disabled plane is (0, 0, 0, 1)), written as clip distances with
// GL_CLIP_DISTANCE0..5 enabled: the geometric clipping glClipPlane does for Java3D's pipeline.
uniform vec4 model_clip[6];
out float gl_ClipDistance[6];
#endif

#ifdef J3D_FLAT
#define J3D_INTERP flat
#else
#define J3D_INTERP smooth
#endif

out float v_eye_depth;              // planar eye-space depth, for fog
J3D_INTERP out vec4 v_color;        // unlit: the vertex colour; lit: primary colour + alpha
#ifdef J3D_TEXTURE
smooth out vec4 v_texcoord;         // (s, t, r, q) after texgen and the texture transform
uniform mat4 tex_transform;         // TextureAttributes' texture transform
uniform int texgen_mode;            // -1 off; TexCoordGeneration OBJECT_LINEAR=0 ... REFLECTION_MAP=4
uniform int texgen_count;           // coordinates generated: 2 (s, t), 3 (+ r), 4 (+ q)
uniform mat4 texgen_planes;         // row i: plane S, T, R, Q (so texgen_planes * p = the 4 dot products)

vec3 eye_normal()
{
#ifdef NORMAL_LOC
    vec3 n = normal_matrix * normal;
#else
    vec3 n = normal_matrix * vec3(0.0, 0.0, 1.0);  // GL's current normal
#endif
    return inst_renormalize != 0.0 ? normalize(n) : n;
}

vec4 texture_coordinates(vec4 world, vec4 eye)
{
    vec4 tc = vec4(0.0, 0.0, 0.0, 1.0);
#ifdef TEXCOORD_0_LOC
    tc.xy = texcoord_0;
#endif
#ifdef TEXCOORD_1_LOC
    tc.zw = texcoord_1;
#endif
    if (texgen_mode >= 0) {
        vec4 g;
        int count = texgen_count;
        if (texgen_mode == 0) {
            g = texgen_planes * vec4(position, 1.0);
        } else if (texgen_mode == 1) {
            g = texgen_planes * world;
        } else {
            vec3 n = eye_normal();
            vec3 u = normalize(eye.xyz / eye.w);
            vec3 r = u - 2.0 * dot(n, u) * n;
            if (texgen_mode == 2) {
                float m = 2.0 * sqrt(r.x * r.x + r.y * r.y + (r.z + 1.0) * (r.z + 1.0));
                g = vec4(r.x / m + 0.5, r.y / m + 0.5, 0.0, 0.0);
                count = 2;  // GL accepts SPHERE_MAP for S and T only
            } else {
                g = vec4(texgen_mode == 3 ? n : r, 0.0);
                count = min(count, 3);  // NORMAL_MAP / REFLECTION_MAP: S, T and R only
            }
        }
        tc.xy = g.xy;
        if (count >= 3) tc.z = g.z;
        if (count == 4) tc.w = g.w;
    }
    return tex_transform * tc;
}
#endif
#ifdef J3D_UNITS
#ifdef J3D_UNIT_COORD_LOC
layout(location = J3D_UNIT_COORD_LOC) in vec4 unit_coord[J3D_UNIT_COORDS];
#endif
smooth out vec4 v_unit_tc[J3D_UNITS];   // per unit (s, t, r, q) after texgen and the texture transform
uniform mat4 unit_transform[J3D_UNITS];
uniform int unit_texgen_mode[J3D_UNITS];
uniform int unit_texgen_count[J3D_UNITS];
uniform mat4 unit_texgen_planes[J3D_UNITS];

vec3 unit_eye_normal()
{
#ifdef NORMAL_LOC
    vec3 n = normal_matrix * normal;
#else
    vec3 n = normal_matrix * vec3(0.0, 0.0, 1.0);  // GL's current normal
#endif
    return inst_renormalize != 0.0 ? normalize(n) : n;
}

vec4 unit_coordinates(int i, vec4 tc, vec4 world, vec4 eye)
{
    int mode = unit_texgen_mode[i];
    if (mode >= 0) {
        vec4 g;
        int count = unit_texgen_count[i];
        if (mode == 0) {
            g = unit_texgen_planes[i] * vec4(position, 1.0);
        } else if (mode == 1) {
            g = unit_texgen_planes[i] * world;
        } else {
            vec3 n = unit_eye_normal();
            vec3 u = normalize(eye.xyz / eye.w);
            vec3 r = u - 2.0 * dot(n, u) * n;
            if (mode == 2) {
                float m = 2.0 * sqrt(r.x * r.x + r.y * r.y + (r.z + 1.0) * (r.z + 1.0));
                g = vec4(r.x / m + 0.5, r.y / m + 0.5, 0.0, 0.0);
                count = 2;
            } else {
                g = vec4(mode == 3 ? n : r, 0.0);
                count = min(count, 3);
            }
        }
        tc.xy = g.xy;
        if (count >= 3) tc.z = g.z;
        if (count == 4) tc.w = g.w;
    }
    return unit_transform[i] * tc;
}

#define J3D_TC(i, k) v_unit_tc[i] = unit_coordinates(i, unit_coord[k], world, eye);
#define J3D_TC0(i) v_unit_tc[i] = unit_coordinates(i, vec4(0.0, 0.0, 0.0, 1.0), world, eye);
#endif
#ifdef J3D_LIT
J3D_INTERP out vec3 v_specular;     // lit: the separate specular colour
#ifdef J3D_TWO_SIDED
J3D_INTERP out vec4 v_color_back;
J3D_INTERP out vec3 v_specular_back;
#endif

uniform vec3 mat_emissive;
uniform vec3 mat_ambient;
uniform vec4 mat_diffuse;           // alpha = 1 - transparency
uniform vec3 mat_specular;
uniform float mat_shininess;
uniform vec3 scene_ambient;         // the acting AmbientLights, summed and clamped
uniform vec4 light_position[J3D_MAX_LIGHTS];     // eye space; w = 0: direction towards the light
uniform vec3 light_color[J3D_MAX_LIGHTS];
uniform vec3 light_attenuation[J3D_MAX_LIGHTS];  // constant, linear, quadratic
uniform vec4 light_spot[J3D_MAX_LIGHTS];         // eye-space unit axis, cos(cut-off)
uniform float light_exponent[J3D_MAX_LIGHTS];

// One light's terms added to the primary (c) and specular (s) sums.  The program is made for its
// light set: J3D_LIGHTS lists the lights in order, J3D_D(i) directional, J3D_P(i) point (no cone),
// J3D_S(i) spot, so each light's code is only what its kind needs and the loop is unrolled.
void add_light(int i, vec3 l, float att, vec3 n, vec4 diffuse, vec3 specular, inout vec3 c, inout vec3 s)
{
    float ndotl = dot(n, l);
    if (ndotl > 0.0) {
        c += att * ndotl * diffuse.rgb * light_color[i];
        float ndoth = max(dot(n, normalize(l + vec3(0.0, 0.0, 1.0))), 0.0);
        s += att * pow(ndoth, mat_shininess) * specular * light_color[i];
    }
}

float attenuation(int i, vec3 eye, out vec3 l)
{
    vec3 d = light_position[i].xyz - eye;
    float dist = length(d);
    l = d / dist;
    vec3 k = light_attenuation[i];
    return 1.0 / (k.x + k.y * dist + k.z * dist * dist);
}

void directional_light(int i, vec3 n, vec4 diffuse, vec3 specular, inout vec3 c, inout vec3 s)
{
    add_light(i, light_position[i].xyz, 1.0, n, diffuse, specular, c, s);
}

void point_light(int i, vec3 n, vec3 eye, vec4 diffuse, vec3 specular, inout vec3 c, inout vec3 s)
{
    vec3 l;
    float att = attenuation(i, eye, l);
    add_light(i, l, att, n, diffuse, specular, c, s);
}

void spot_light(int i, vec3 n, vec3 eye, vec4 diffuse, vec3 specular, inout vec3 c, inout vec3 s)
{
    vec3 l;
    float att = attenuation(i, eye, l);
    vec4 spot = light_spot[i];
    float cosine = dot(-l, spot.xyz);
    if (cosine < spot.w) {
        att = 0.0;
    } else if (light_exponent[i] != 0.0) {
        att *= pow(max(cosine, 0.0), light_exponent[i]);
    }
    add_light(i, l, att, n, diffuse, specular, c, s);
}

#define J3D_D(i) directional_light(i, n, diffuse, specular, c, s);
#define J3D_P(i) point_light(i, n, eye, diffuse, specular, c, s);
#define J3D_S(i) spot_light(i, n, eye, diffuse, specular, c, s);

void shade(vec3 n, vec3 eye, vec3 emissive, vec3 ambient, vec4 diffuse, vec3 specular,
           out vec4 primary, out vec3 secondary)
{
    vec3 c = emissive + ambient * scene_ambient;
    vec3 s = vec3(0.0);
#ifdef J3D_LIGHTS
    J3D_LIGHTS
#endif
    primary = vec4(clamp(c, 0.0, 1.0), clamp(diffuse.a, 0.0, 1.0));
    secondary = clamp(s, 0.0, 1.0);
}
#endif

void main()
{
    vec4 world = inst_m * vec4(position, 1.0);
    vec4 eye = V * world;
    gl_Position = P * eye;
    v_eye_depth = abs(eye.z / eye.w);
#ifdef J3D_MODEL_CLIP
    for (int i = 0; i < 6; i++) gl_ClipDistance[i] = dot(model_clip[i], world);
#endif
#ifdef J3D_TEXTURE
    v_texcoord = texture_coordinates(world, eye);
#endif
#ifdef J3D_UNITS
    J3D_UNIT_SOURCES
#endif
#ifdef J3D_LIT
    vec3 emissive = mat_emissive;
    vec3 ambient = mat_ambient;
    vec4 diffuse = mat_diffuse;
    vec3 specular = mat_specular;
#ifdef J3D_COLOR_TARGET
    // (defined with COLOR_0_LOC only) GL_COLOR_MATERIAL: the vertex colour replaces the target colour; its alpha scales the material's.
#if J3D_COLOR_TARGET == 0 || J3D_COLOR_TARGET == 4
    ambient = color_0.rgb;
#endif
#if J3D_COLOR_TARGET == 1
    emissive = color_0.rgb;
#endif
#if J3D_COLOR_TARGET == 2 || J3D_COLOR_TARGET == 4
    diffuse.rgb = color_0.rgb;
#endif
#if J3D_COLOR_TARGET == 3
    specular = color_0.rgb;
#endif
    diffuse.a *= color_0.a;
#endif
    vec3 n = normal_matrix * normal;
    if (inst_renormalize != 0.0) n = normalize(n);
    shade(n, eye.xyz / eye.w, emissive, ambient, diffuse, specular, v_color, v_specular);
#ifdef J3D_TWO_SIDED
    shade(-n, eye.xyz / eye.w, emissive, ambient, diffuse, specular, v_color_back, v_specular_back);
#endif
#else
#ifdef COLOR_0_LOC
    v_color = color_0;
#else
    v_color = vec4(1.0);
#endif
#endif
}
