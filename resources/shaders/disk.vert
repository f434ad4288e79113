#version 330 core
// One instanced quad per disk; the fragment shader cuts the circle out of it (Box2D samples/draw.c).
layout(location = 0) in vec2 a_corner;   // quad corner in [-1, 1]^2
layout(location = 1) in vec3 a_xzr;      // centre [m], radius [m]
layout(location = 2) in vec2 a_stick;    // velocity stick, in units of the radius
layout(location = 3) in float a_outline; // outline width, fraction of the radius
layout(location = 4) in vec4 a_fill;
layout(location = 5) in vec4 a_line;

uniform mat4 u_clip;       // world -> clip (rotation, pan, zoom)
uniform float u_offsetX;   // period shift for the ghost copies [m]
uniform float u_pixel;     // size of one device pixel in metres
uniform float u_sticks;    // 1: draw the velocity sticks, 0: level of detail hides them (too small to read)

out vec2 v_local;
flat out vec2 v_stick;
flat out float v_outline;
flat out vec4 v_fill;
flat out vec4 v_line;
flat out float v_aa;

void main() {
  vec2 p = a_xzr.xy + vec2(u_offsetX, 0.0) + a_corner * a_xzr.z;
  gl_Position = u_clip * vec4(p, 0.0, 1.0);
  v_local = a_corner;
  v_stick = a_stick * u_sticks;
  v_aa = u_pixel / max(a_xzr.z, 1e-12);  // one pixel in units of the radius
  v_outline = max(a_outline, 1.2 * v_aa); // never thinner than a pixel, so edges stay visible when small
  v_fill = a_fill;
  v_line = a_line;
}
