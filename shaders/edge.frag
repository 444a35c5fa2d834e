#version 330 core
uniform vec4 uColor;  // straight alpha
out vec4 fragColor;

void main() {
  fragColor = vec4(uColor.rgb * uColor.a, uColor.a);
}
