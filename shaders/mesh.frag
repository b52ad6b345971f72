#version 330 core
// Lambert + Blinn shading with a uniform colour (two-sided: normals facing away are flipped).
in vec3 v_world;
in vec3 v_normal;

uniform vec4 u_color;
uniform vec3 u_light_dir;  // towards the light, world
uniform vec3 u_eye;

out vec4 frag_color;

void main() {
  vec3 n = normalize(v_normal);
  vec3 view = normalize(u_eye - v_world);
  if (dot(n, view) < 0.0) n = -n;
  float diffuse = max(dot(n, u_light_dir), 0.0);
  float specular = pow(max(dot(n, normalize(u_light_dir + view)), 0.0), 48.0);
  frag_color = vec4(u_color.rgb * (0.45 + 0.55 * diffuse) + vec3(0.15 * specular), u_color.a);
}
