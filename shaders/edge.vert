#version 330 core
// Feature edges of meshes, expanded to screen-space quads by edge.geom.
layout(location = 0) in vec3 aPosition;

uniform mat4 uModelView;
uniform mat4 uProjection;

void main() {
  gl_Position = uProjection * (uModelView * vec4(aPosition, 1.0));
}
