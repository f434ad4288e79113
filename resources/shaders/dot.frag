#version 330 core
flat in vec4 v_fill;
uniform float u_opacity;
out vec4 o_color;
void main() { o_color = vec4(v_fill.rgb, v_fill.a * u_opacity); }
