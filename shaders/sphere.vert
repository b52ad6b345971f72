#version 330 core
// The unit sphere is drawn exactly: this pass covers a polygon round its image on the screen (clip
// positions computed on the CPU) and sphere.frag intersects each pixel's ray with the sphere.
layout(location = 0) in vec4 a_clip;

void main() { gl_Position = a_clip; }
