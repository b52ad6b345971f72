#version 330 core
// Triangles tessellated on the CPU (wide polylines, markers, planes, frames), already in clip
// space, each vertex with its own colour.
layout(location = 0) in vec4 a_clip;
layout(location = 1) in vec4 a_color;

out vec4 v_color;

void main() {
  v_color = a_color;
  gl_Position = a_clip;
}
