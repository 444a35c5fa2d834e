#version 330 core
// Glyph coverage from the stb_truetype atlas, as premultiplied colour.
in vec2 vTexCoord;

uniform sampler2D uAtlas;
uniform vec4 uColor;  // straight alpha

out vec4 fragColor;

void main() {
  float coverage = texture(uAtlas, vTexCoord).r * uColor.a;
  fragColor = vec4(uColor.rgb * coverage, coverage);
}
