#version 330 core
// The unit sphere S^2, per fragment: ray-sphere intersection, the scalar field at the hit point x,
// a colour map, Lambert + Blinn shading, exact depth, and an analytic anti-aliased silhouette.
//
// The field (paper eq. 12, or a Gaussian's / a mixture's log density, eq. 6) is not evaluated
// here: the renderer bakes it once per field into the six faces of a cube map stored as one float
// texture with a one-texel apron round each face (render/field_grid.hpp), and this shader looks
// the value up at x, filtered bilinearly as a value (R32F, GL_LINEAR), then colours it. Colour
// map, range and contour lines are per pixel, from the looked-up value.
//
// Variants, defined by the renderer after the #version line: FIELD (0 plain colour, 1 heatmap),
// COLORMAP (0 paper, 1 viridis), CONTOURS (0, 1), OUTPUT_VALUE (1: the raw value into a float
// target, no shading). llvmpipe runs both sides of a branch even when its condition is uniform,
// so what a draw does not need is not compiled in.
#ifndef FIELD
#define FIELD 0
#endif
#ifndef COLORMAP
#define COLORMAP 0
#endif
#ifndef CONTOURS
#define CONTOURS 0
#endif
#ifndef OUTPUT_VALUE
#define OUTPUT_VALUE 0
#endif

uniform vec2 u_viewport;        // pixels
uniform vec3 u_eye;
uniform vec3 u_forward;
uniform vec3 u_right;
uniform vec3 u_up;
uniform vec2 u_half_extent;     // perspective: tan(fov/2) * (aspect, 1); ortho: half width/height
uniform int u_orthographic;
uniform vec3 u_depth_coeffs;    // perspective: ndc z = a + b / view_depth (a, b, 0); ortho: (a, b, 1)
uniform float u_footprint;      // world size of a pixel at the sphere (perspective: at its rim)

uniform sampler2D u_field;      // the baked field: 3 x 2 faces of (N + 2)^2 texels
uniform float u_face_size;      // N
uniform vec2 u_atlas_scale;     // 1 / (atlas width, height)
uniform vec2 u_range;           // (low, high) of the colour map
uniform float u_contour_levels; // lines at low + (high - low) k / (levels + 1), k = 1..levels
uniform vec4 u_contour_color;
uniform float u_contour_width;  // pixels

uniform vec4 u_color;           // plain colour; its alpha is the opacity of the sphere
uniform vec3 u_light_dir;       // towards the light, world

out vec4 frag_color;

// The atlas coordinate of direction r: its cube face (GL's table, field_grid.hpp), the face
// coordinates (s, t) in [0, 1], then the face's block of the atlas, past its apron.
vec2 atlas_coordinate(vec3 r) {
  vec3 a = abs(r);
  float face, ma;
  vec2 st;
  if (a.x >= a.y && a.x >= a.z) {
    face = r.x > 0.0 ? 0.0 : 1.0;
    ma = a.x;
    st = vec2(r.x > 0.0 ? -r.z : r.z, -r.y);
  } else if (a.y >= a.z) {
    face = r.y > 0.0 ? 2.0 : 3.0;
    ma = a.y;
    st = vec2(r.x, r.y > 0.0 ? r.z : -r.z);
  } else {
    face = r.z > 0.0 ? 4.0 : 5.0;
    ma = a.z;
    st = vec2(r.z > 0.0 ? r.x : -r.x, -r.y);
  }
  st = 0.5 * st / ma + 0.5;
  vec2 block = vec2(face - 3.0 * floor(face / 3.0), floor(face / 3.0)) * (u_face_size + 2.0);
  return (block + 1.0 + st * u_face_size) * u_atlas_scale;
}

#if COLORMAP == 1
// Viridis, 9 samples at t = 0, 1/8, ..., 1, linearly interpolated (same table as colormap.cpp).
vec3 colour_map(float t) {
  const vec3 stops[9] = vec3[9](vec3(0.267, 0.005, 0.329), vec3(0.283, 0.141, 0.458),
                                vec3(0.230, 0.322, 0.546), vec3(0.164, 0.471, 0.558),
                                vec3(0.128, 0.567, 0.551), vec3(0.135, 0.659, 0.518),
                                vec3(0.369, 0.789, 0.383), vec3(0.678, 0.864, 0.190),
                                vec3(0.993, 0.906, 0.144));
  float x = t * 8.0;
  int i = min(int(x), 7);
  return mix(stops[i], stops[i + 1], x - float(i));
}
#else
// MATLAB-jet-like: low blue, high red.
vec3 colour_map(float t) {
  return clamp(vec3(1.5) - abs(4.0 * t - vec3(3.0, 2.0, 1.0)), 0.0, 1.0);
}
#endif

void main() {
  vec2 ndc = 2.0 * gl_FragCoord.xy / u_viewport - 1.0;
  vec3 across = u_right * (ndc.x * u_half_extent.x) + u_up * (ndc.y * u_half_extent.y);
  vec3 origin, dir;
  if (u_orthographic == 1) {
    origin = u_eye + across;
    dir = u_forward;
  } else {
    origin = u_eye;
    dir = normalize(u_forward + across);
  }
  // Closest approach of the ray to the centre, and the hit point.
  float b = dot(origin, dir);
  vec3 closest = origin - b * dir;
  float d2 = dot(closest, closest);
  vec3 x;
  float t;  // distance along the ray to x
  if (d2 <= 1.0) {
    t = -b - sqrt(1.0 - d2);
    x = origin + t * dir;
  } else {
#if OUTPUT_VALUE == 1
    discard;
#endif
    t = -b;
    x = closest * inversesqrt(d2);  // the silhouette point nearest to this ray
  }
#if OUTPUT_VALUE == 0
  // Anti-aliased silhouette: cover by the ray's distance inside it, in pixels (1 inside).
  float coverage = clamp(0.5 + (1.0 - sqrt(d2)) / u_footprint, 0.0, 1.0);
  if (coverage <= 0.0) discard;
#endif
  // Depth of x from its distance along the view axis (the projection's z row, without a mat4).
  float view_depth = t * dot(dir, u_forward) + dot(origin - u_eye, u_forward);
  float ndc_z = u_depth_coeffs.z == 1.0 ? u_depth_coeffs.x + u_depth_coeffs.y * view_depth
                                        : u_depth_coeffs.x + u_depth_coeffs.y / view_depth;
  gl_FragDepth = clamp(0.5 * ndc_z + 0.5, 0.0, 1.0);

#if FIELD == 1
  float value = textureLod(u_field, atlas_coordinate(x), 0.0).r;
#endif
#if OUTPUT_VALUE == 1
  frag_color = vec4(value, 0.0, 0.0, 1.0);
#else
#if FIELD == 1
  float u = (value - u_range.x) / max(u_range.y - u_range.x, 1e-30);
  vec3 base = colour_map(clamp(u, 0.0, 1.0));
#else
  vec3 base = u_color.rgb;
#endif
  vec3 n = x;
  vec3 view = normalize(u_eye - x);
  float diffuse = max(dot(n, u_light_dir), 0.0);
  float s1 = max(dot(n, normalize(u_light_dir + view)), 0.0);
  float s4 = (s1 * s1) * (s1 * s1);
  float s16 = (s4 * s4) * (s4 * s4);
  float specular = s16 * s16 * s16;  // s1^48 without pow (exp2/log2 are slow on llvmpipe)
  vec3 lit = base * (0.55 + 0.45 * diffuse) + vec3(0.12 * specular);
#if FIELD == 1 && CONTOURS == 1
  // Distance to the nearest level in pixels: |level index - nearest integer| over its
  // screen-space rate of change; the line unlit, as polylines are.
  float k = u * (u_contour_levels + 1.0);
  float nearest = clamp(floor(k + 0.5), 1.0, u_contour_levels);
  float pixels = abs(k - nearest) / max(fwidth(k), 1e-30);
  float line = clamp(0.5 * u_contour_width + 0.5 - pixels, 0.0, 1.0) * u_contour_color.a;
  lit = mix(lit, u_contour_color.rgb, line);
#endif
  frag_color = vec4(lit, u_color.a * coverage);
#endif
}
