#version 330 core
// The unit sphere S^2, per fragment: ray-sphere intersection, the scalar field at the hit point x,
// a colour map, Lambert + Blinn shading, exact depth, and an analytic anti-aliased silhouette.
//
// Field (paper eq. 12 and the Gaussian of eq. 6 on S^2, see NOTES.md): each term is
//   term_k(x) = c_k - 1/2 u_k^T Lambda_k u_k,   u_k = Log_{mu_k}(x) = Log_e(R_k^T x),
//   Log_e(y) = atan2(|y_xy|, y_z) y_xy / |y_xy|,
// combined as a sum (a Gaussian, or the true log-likelihood of a product of Gaussians) or as a
// log-sum-exp (a mixture, c_k including log pi_k).

// TERM_COUNT (0 to 16) is defined by the renderer, which compiles one variant per count: loops
// of constant length unroll and index the uniform arrays with constants, which llvmpipe runs far
// faster than a loop bounded by a uniform.
#ifndef TERM_COUNT
#define TERM_COUNT 0
#endif
const int kMaxTerms = 16;
const int kTerms = TERM_COUNT;

uniform vec2 u_viewport;        // pixels
uniform vec3 u_eye;
uniform vec3 u_forward;
uniform vec3 u_right;
uniform vec3 u_up;
uniform vec2 u_half_extent;     // perspective: tan(fov/2) * (aspect, 1); ortho: half width/height
uniform int u_orthographic;
uniform vec3 u_depth_coeffs;     // perspective: ndc z = a + b / view_depth (a, b, 0); ortho: (a, b, 1)
uniform float u_pixel_angle;    // perspective: world size of a pixel per unit distance
uniform float u_pixel_size;     // orthographic: world size of a pixel

uniform int u_log_sum_exp;
uniform mat3 u_rotation_t[kMaxTerms];  // R_e^mu transposed
uniform mat2 u_precision[kMaxTerms];   // Lambda = Sigma^-1
uniform float u_constant[kMaxTerms];
uniform int u_colormap;         // 0 paper (blue to red), 1 viridis
uniform vec2 u_range;           // (low, high) of the colour map
uniform int u_output_value;     // 1: write the raw field value (float target), no shading

uniform vec4 u_color;           // plain colour; its alpha is the opacity of the sphere
uniform vec3 u_light_dir;       // towards the light, world

out vec4 frag_color;

// atan2(s, z) for s >= 0, in [0, pi]: the angle of a unit vector from the pole. Reduced to
// atan(t), t in [0, 1], by the octant, with the polynomial of Abramowitz & Stegun 4.4.49 (error
// 2e-8 on [0, 1]). Accurate near both poles (unlike acos) and much cheaper on llvmpipe than the
// built-in atan.
float angle_from_pole(float s, float z) {
  float az = abs(z);
  float t = min(s, az) / max(max(s, az), 1e-30);
  float t2 = t * t;
  float p = -0.0161657367 + t2 * 0.0028662257;
  p = 0.0429096138 + t2 * p;
  p = -0.0752896400 + t2 * p;
  p = 0.1065626393 + t2 * p;
  p = -0.1420889944 + t2 * p;
  p = 0.1999355085 + t2 * p;
  p = -0.3333314528 + t2 * p;
  float r = t + t * t2 * p;
  r = s > az ? 1.57079633 - r : r;
  return z < 0.0 ? 3.14159265 - r : r;
}

// term_k(x) = c_k - 1/2 Log_k(x)^T Lambda_k Log_k(x), Log_k(x) = angle * dir with y = R_k^T x
// (Log_e in the mean's frame), angle the angle of y from the pole and dir = y_xy / |y_xy|.
float field_term(int k, vec3 x) {
  vec3 y = u_rotation_t[k] * x;
  float s = length(y.xy);
  float angle = angle_from_pole(s, y.z);
  vec2 dir = s > 1e-20 ? y.xy / s : vec2(1.0, 0.0);
  float q = angle * angle * dot(dir, u_precision[k] * dir);
  return u_constant[k] - 0.5 * q;
}

float field(vec3 x) {
  if (u_log_sum_exp == 0) {
    float sum = 0.0;
    for (int k = 0; k < kTerms; ++k) sum += field_term(k, x);
    return sum;
  }
  float terms[kMaxTerms];
  float top = -3.4e38;
  for (int k = 0; k < kTerms; ++k) {
    terms[k] = field_term(k, x);
    top = max(top, terms[k]);
  }
  float sum = 0.0;
  for (int k = 0; k < kTerms; ++k) sum += exp(terms[k] - top);
  return top + log(sum);
}

// MATLAB-jet-like: low blue, high red.
vec3 paper_map(float t) {
  return clamp(vec3(1.5) - abs(4.0 * t - vec3(3.0, 2.0, 1.0)), 0.0, 1.0);
}

// Viridis, 9 samples at t = 0, 1/8, ..., 1, linearly interpolated (same table as colormap.cpp).
vec3 viridis_map(float t) {
  const vec3 stops[9] = vec3[9](vec3(0.267, 0.005, 0.329), vec3(0.283, 0.141, 0.458),
                                vec3(0.230, 0.322, 0.546), vec3(0.164, 0.471, 0.558),
                                vec3(0.128, 0.567, 0.551), vec3(0.135, 0.659, 0.518),
                                vec3(0.369, 0.789, 0.383), vec3(0.678, 0.864, 0.190),
                                vec3(0.993, 0.906, 0.144));
  float x = t * 8.0;
  int i = min(int(x), 7);
  return mix(stops[i], stops[i + 1], x - float(i));
}

void main() {
  vec2 ndc = 2.0 * gl_FragCoord.xy / u_viewport - 1.0;
  vec3 origin, dir;
  if (u_orthographic == 1) {
    origin = u_eye + u_right * (ndc.x * u_half_extent.x) + u_up * (ndc.y * u_half_extent.y);
    dir = u_forward;
  } else {
    origin = u_eye;
    dir = normalize(u_forward + u_right * (ndc.x * u_half_extent.x) + u_up * (ndc.y * u_half_extent.y));
  }
  // Closest approach of the ray to the centre, and the hit point.
  float b = dot(origin, dir);
  vec3 closest = origin - b * dir;
  float d2 = dot(closest, closest);
  // World size of a pixel at the sphere (perspective: at the distance of its rim).
  float footprint = u_orthographic == 1 ? u_pixel_size
                                        : u_pixel_angle * sqrt(max(dot(u_eye, u_eye) - 1.0, 1e-6));
  vec3 x;
  float coverage = 1.0;
  float t;  // distance along the ray to x
  if (d2 <= 1.0) {
    t = -b - sqrt(1.0 - d2);
    x = origin + t * dir;
  } else {
    if (u_output_value == 1) discard;
    t = -b;
    x = closest * inversesqrt(d2);  // the silhouette point nearest to this ray
  }
  if (u_output_value == 0 && d2 > 1.0 - 4.0 * footprint) {
    // Anti-aliased silhouette, within a few pixels of the rim: cover by the ray's distance
    // inside it, in pixels.
    coverage = clamp(0.5 + (1.0 - sqrt(d2)) / footprint, 0.0, 1.0);
    if (coverage <= 0.0) discard;
  }
  // Depth of x from its distance along the view axis (the projection's z row, without a mat4).
  float view_depth = t * dot(dir, u_forward) + dot(origin - u_eye, u_forward);
  float ndc_z = u_depth_coeffs.z == 1.0 ? u_depth_coeffs.x + u_depth_coeffs.y * view_depth
                                        : u_depth_coeffs.x + u_depth_coeffs.y / view_depth;
  gl_FragDepth = clamp(0.5 * ndc_z + 0.5, 0.0, 1.0);

  float value = kTerms > 0 ? field(x) : 0.0;
  if (u_output_value == 1) {
    frag_color = vec4(value, 0.0, 0.0, 1.0);
    return;
  }
  vec3 base = u_color.rgb;
  if (kTerms > 0) {
    float t = clamp((value - u_range.x) / max(u_range.y - u_range.x, 1e-30), 0.0, 1.0);
    base = u_colormap == 1 ? viridis_map(t) : paper_map(t);
  }
  vec3 n = x;
  vec3 view = normalize(u_eye - x);
  float diffuse = max(dot(n, u_light_dir), 0.0);
  float s1 = max(dot(n, normalize(u_light_dir + view)), 0.0);
  float s4 = (s1 * s1) * (s1 * s1);
  float s16 = (s4 * s4) * (s4 * s4);
  float specular = s16 * s16 * s16;  // s1^48 without pow (exp2/log2 are slow on llvmpipe)
  vec3 lit = base * (0.55 + 0.45 * diffuse) + vec3(0.12 * specular);
  frag_color = vec4(lit, u_color.a * coverage);
}
