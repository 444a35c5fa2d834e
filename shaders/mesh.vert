#version 330 core
// Lit surfaces: positions and normals to view space for Blinn-Phong shading.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;

uniform mat4 uModelView;
uniform mat4 uProjection;
uniform mat3 uNormalMatrix;  // inverse transpose of uModelView's linear part (handles mirrors)

out vec3 vPosition;
out vec3 vNormal;

void main() {
  vec4 viewPosition = uModelView * vec4(aPosition, 1.0);
  vPosition = viewPosition.xyz;
  vNormal = uNormalMatrix * aNormal;
  gl_Position = uProjection * viewPosition;
}
