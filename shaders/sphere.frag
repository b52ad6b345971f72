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
// Variants, defined by the renderer after the #version line: ORTHOGRAPHIC (0, 1), FIELD (0 plain
// colour, 1 heatmap), COLORMAP (0 paper, 1 viridis), CONTOURS (0, 1), OUTPUT_VALUE (1: the raw
// value into a float target, no shading). llvmpipe runs both sides of a branch even when its
// condition is uniform, and each operation per pixel counts (a 1024x1024 frame is a million of
// them): what a draw does not need is not compiled in, and what depends on the camera alone is
// computed once on the CPU (the ray of each pixel is affine in its position).
#ifndef ORTHOGRAPHIC
#define ORTHOGRAPHIC 0
#endif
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

// The ray through pixel position p = gl_FragCoord.xy: perspective, from u_eye along
// d = u_ray + p.x u_ray_dx + p.y u_ray_dy (not unit: d . forward = 1, so the parameter t of
// u_eye + t d is the depth along the view axis); orthographic, from o = u_ray + p.x u_ray_dx +
// p.y u_ray_dy along the unit forward u_forward.
uniform vec3 u_ray;
uniform vec3 u_ray_dx;
uniform vec3 u_ray_dy;
uniform vec3 u_eye;
uniform vec3 u_forward;
uniform vec2 u_depth;           // window depth = u_depth.x + u_depth.y / t (ortho: * t)
uniform float u_footprint;      // world size of a pixel at the sphere (perspective: at its rim)

uniform sampler2D u_field;      // the baked field: 3 x 2 faces of (N + 2)^2 texels
uniform float u_face_size;      // N
uniform vec2 u_atlas_scale;     // 1 / (atlas width, height)
uniform vec2 u_range;           // t = value * u_range.x + u_range.y: 0 at low, 1 at high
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
  vec2 p = gl_FragCoord.xy;
#if ORTHOGRAPHIC == 1
  vec3 o = u_ray + p.x * u_ray_dx + p.y * u_ray_dy;
  vec3 d = u_forward;
  float b = dot(o, d);
  float d2 = dot(o, o) - b * b;  // squared distance of the ray from the centre
  float disc = 1.0 - d2;
  float t = disc >= 0.0 ? -b - sqrt(disc) : -b;  // the hit, or the closest approach
  vec3 x = o + t * d;
  float depth = u_depth.x + u_depth.y * t;
#else
  vec3 d = u_ray + p.x * u_ray_dx + p.y * u_ray_dy;
  float a = dot(d, d);
  float inv_a = 1.0 / a;
  float b = dot(u_eye, d);
  float d2 = dot(u_eye, u_eye) - b * b * inv_a;  // squared distance of the ray from the centre
  float disc = 1.0 - d2;
  float t = (disc >= 0.0 ? -b - sqrt(disc * a) : -b) * inv_a;  // the hit, or the closest approach
  vec3 x = u_eye + t * d;
  float depth = u_depth.x + u_depth.y / t;
#endif
  if (disc < 0.0) {
#if OUTPUT_VALUE == 1
    discard;
#else
    x *= inversesqrt(dot(x, x));  // the silhouette point nearest to this ray
#endif
  }
#if OUTPUT_VALUE == 0
  // Anti-aliased silhouette: cover by the ray's distance inside it, in pixels (1 inside).
  float coverage = clamp(0.5 + (1.0 - sqrt(d2)) / u_footprint, 0.0, 1.0);
  if (coverage <= 0.0) discard;
#endif
  gl_FragDepth = clamp(depth, 0.0, 1.0);

#if FIELD == 1
  float value = textureLod(u_field, atlas_coordinate(x), 0.0).r;
#endif
#if OUTPUT_VALUE == 1
  frag_color = vec4(value, 0.0, 0.0, 1.0);
#else
#if FIELD == 1
  float u = value * u_range.x + u_range.y;
  vec3 base = colour_map(clamp(u, 0.0, 1.0));
#else
  vec3 base = u_color.rgb;
#endif
  vec3 n = x;
#if ORTHOGRAPHIC == 1
  vec3 view = -u_forward;
#else
  vec3 view = -d * inversesqrt(a);
#endif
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
