#version 330 core
layout(location = 0) in vec2 a_pos;  // world [m]
uniform mat4 u_clip;
void main() { gl_Position = u_clip * vec4(a_pos, 0.0, 1.0); }
