#version 330 core
// Each edge becomes a quad uWidthPx pixels wide, so outlines keep their weight at any image
// size (core-profile GL has no wide lines).
layout(lines) in;
layout(triangle_strip, max_vertices = 4) out;

uniform vec2 uViewportPx;
uniform float uWidthPx;

void main() {
  vec4 a = gl_in[0].gl_Position;
  vec4 b = gl_in[1].gl_Position;
  if (a.w <= 0.0 || b.w <= 0.0) {
    return;  // behind the camera: never the case for a framed figure
  }
  vec2 sa = a.xy / a.w * uViewportPx * 0.5;
  vec2 sb = b.xy / b.w * uViewportPx * 0.5;
  vec2 direction = sb - sa;
  float len = length(direction);
  if (len < 1e-6) {
    return;
  }
  direction /= len;
  vec2 normal = vec2(-direction.y, direction.x) * (0.5 * uWidthPx);
  // Extend past the ends by half the width, so that the corners of an outline close.
  vec2 along = direction * (0.5 * uWidthPx);
  vec2 toClip = 2.0 / uViewportPx;
  gl_Position = vec4((sa - along + normal) * toClip * a.w, a.z, a.w);
  EmitVertex();
  gl_Position = vec4((sa - along - normal) * toClip * a.w, a.z, a.w);
  EmitVertex();
  gl_Position = vec4((sb + along + normal) * toClip * b.w, b.z, b.w);
  EmitVertex();
  gl_Position = vec4((sb + along - normal) * toClip * b.w, b.z, b.w);
  EmitVertex();
  EndPrimitive();
}
