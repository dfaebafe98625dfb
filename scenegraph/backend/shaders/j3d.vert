#version 330 core
// Java3D's fixed-function pipeline, per vertex (OpenGL 1.x lighting, the way Java3D sets it up):
//   C = E + A_m * scene_ambient + sum_i att_i * spot_i * (D_m * L_i * max(N.L, 0) + S_m * L_i * max(N.H, 0)^shininess)
// in eye space, non-local viewer (H = normalize(L + (0,0,1))), separate specular colour (the specular sum
// is kept apart and added after the primary colour is clamped), each colour clamped to [0, 1], no gamma.
// Defines (pyrender's ShaderProgramCache substitutes them): NORMAL_LOC, COLOR_0_LOC, INST_M_LOC (vertex
// layout), J3D_LIT (lighting on), J3D_FLAT (SHADE_FLAT: colours not interpolated, GL's last vertex
// provokes), J3D_TWO_SIDED (two-sided lighting: back faces lit with the flipped normal),
// J3D_MAX_LIGHTS (size of the light arrays).

layout(location = 0) in vec3 position;
#ifdef NORMAL_LOC
layout(location = NORMAL_LOC) in vec3 normal;
#endif
#ifdef COLOR_0_LOC
layout(location = COLOR_0_LOC) in vec4 color_0;
#endif
layout(location = INST_M_LOC) in mat4 inst_m;

uniform mat4 M;
uniform mat4 V;
uniform mat4 P;

#ifdef J3D_FLAT
#define J3D_INTERP flat
#else
#define J3D_INTERP smooth
#endif

out float v_eye_depth;              // planar eye-space depth, for fog
J3D_INTERP out vec4 v_color;        // unlit: the vertex colour; lit: primary colour + alpha
#ifdef J3D_LIT
J3D_INTERP out vec3 v_specular;     // lit: the separate specular colour
#ifdef J3D_TWO_SIDED
J3D_INTERP out vec4 v_color_back;
J3D_INTERP out vec3 v_specular_back;
#endif

uniform mat3 normal_matrix;         // eye-space normal transform (inverse transpose, GL_RESCALE_NORMAL factor)
uniform int normalize_normals;      // 1 under a non-uniform scale (GL_NORMALIZE)
uniform vec3 mat_emissive;
uniform vec3 mat_ambient;
uniform vec4 mat_diffuse;           // alpha = 1 - transparency
uniform vec3 mat_specular;
uniform float mat_shininess;
uniform int color_target;           // Material colour target replaced by vertex colours (-1: none)
uniform vec3 scene_ambient;         // the acting AmbientLights, summed and clamped
uniform int n_lights;
uniform vec4 light_position[J3D_MAX_LIGHTS];     // eye space; w = 0: direction towards the light
uniform vec3 light_color[J3D_MAX_LIGHTS];
uniform vec3 light_attenuation[J3D_MAX_LIGHTS];  // constant, linear, quadratic
uniform vec4 light_spot[J3D_MAX_LIGHTS];         // eye-space unit axis, cos(cut-off) (-2: no cone)
uniform float light_exponent[J3D_MAX_LIGHTS];

void shade(vec3 n, vec3 eye, vec3 emissive, vec3 ambient, vec4 diffuse, vec3 specular,
           out vec4 primary, out vec3 secondary)
{
    vec3 c = emissive + ambient * scene_ambient;
    vec3 s = vec3(0.0);
    for (int i = 0; i < n_lights; i++) {
        vec4 lp = light_position[i];
        vec3 l;
        float att = 1.0;
        if (lp.w == 0.0) {
            l = lp.xyz;
        } else {
            vec3 d = lp.xyz - eye;
            float dist = length(d);
            l = d / dist;
            vec3 k = light_attenuation[i];
            att = 1.0 / (k.x + k.y * dist + k.z * dist * dist);
            vec4 spot = light_spot[i];
            if (spot.w > -1.5) {
                float cosine = dot(-l, spot.xyz);
                if (cosine < spot.w) {
                    att = 0.0;
                } else if (light_exponent[i] != 0.0) {
                    att *= pow(max(cosine, 0.0), light_exponent[i]);
                }
            }
        }
        float ndotl = dot(n, l);
        if (ndotl > 0.0) {
            c += att * ndotl * diffuse.rgb * light_color[i];
            float ndoth = max(dot(n, normalize(l + vec3(0.0, 0.0, 1.0))), 0.0);
            s += att * pow(ndoth, mat_shininess) * specular * light_color[i];
        }
    }
    primary = vec4(clamp(c, 0.0, 1.0), clamp(diffuse.a, 0.0, 1.0));
    secondary = clamp(s, 0.0, 1.0);
}
#endif

void main()
{
    gl_Position = P * V * M * inst_m * vec4(position, 1);
    vec4 eye = V * M * inst_m * vec4(position, 1.0);
    v_eye_depth = abs(eye.z / eye.w);
#ifdef J3D_LIT
    vec3 emissive = mat_emissive;
    vec3 ambient = mat_ambient;
    vec4 diffuse = mat_diffuse;
    vec3 specular = mat_specular;
#ifdef COLOR_0_LOC
    // GL_COLOR_MATERIAL: the vertex colour replaces the target colour; its alpha scales the material's.
    if (color_target == 0 || color_target == 4) ambient = color_0.rgb;
    if (color_target == 1) emissive = color_0.rgb;
    if (color_target == 2 || color_target == 4) diffuse.rgb = color_0.rgb;
    if (color_target == 3) specular = color_0.rgb;
    if (color_target >= 0) diffuse.a *= color_0.a;
#endif
    vec3 n = normal_matrix * normal;
    if (normalize_normals != 0) n = normalize(n);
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
