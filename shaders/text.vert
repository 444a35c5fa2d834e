#version 330 core
// Label glyph quads, given in pixels (x right, y down from the top-left corner).
layout(location = 0) in vec2 aPixel;
layout(location = 1) in vec2 aTexCoord;

uniform vec2 uViewportPx;

out vec2 vTexCoord;

void main() {
  vTexCoord = aTexCoord;
  gl_Position = vec4(aPixel.x / uViewportPx.x * 2.0 - 1.0, 1.0 - aPixel.y / uViewportPx.y * 2.0,
                     0.0, 1.0);
}
