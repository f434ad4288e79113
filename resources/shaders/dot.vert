#version 330 core
// Level of detail for disks smaller than a couple of pixels: one point per disk, its fill colour, no ring
// and no stick (a quad would cost two triangles and a fragment shader for less than a pixel of disk).
layout(location = 1) in vec3 a_xzr;      // centre [m], radius [m]
layout(location = 4) in vec4 a_fill;

uniform mat4 u_clip;
uniform float u_offsetX;
uniform float u_pixel;     // size of one device pixel in metres

flat out vec4 v_fill;

void main() {
  gl_Position = u_clip * vec4(a_xzr.xy + vec2(u_offsetX, 0.0), 0.0, 1.0);
  gl_PointSize = max(1.0, 2.0 * a_xzr.z / u_pixel);
  v_fill = a_fill;
}
