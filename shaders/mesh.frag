#version 330 core
// Blinn-Phong with a key and a fill light fixed to the camera, on a high ambient level so
// colours stay clean (the outlines carry the shape, as in a technical illustration). Output is premultiplied alpha;
// the renderer converts the read-back image to straight alpha.
in vec3 vPosition;
in vec3 vNormal;

uniform vec4 uColor;  // straight alpha
uniform float uSpecular;

out vec4 fragColor;

const vec3 kKey = normalize(vec3(-0.3, 0.4, 0.9));
const vec3 kFill = normalize(vec3(0.6, -0.55, 0.6));

void main() {
  vec3 toEye = normalize(-vPosition);
  vec3 n = normalize(vNormal);
  // Light the side that faces the camera, whatever the winding (improper transforms reverse it).
  if (dot(n, toEye) < 0.0) {
    n = -n;
  }
  float diffuse = 0.32 * max(dot(n, kKey), 0.0) + 0.14 * max(dot(n, kFill), 0.0);
  float specular = uSpecular * pow(max(dot(n, normalize(kKey + toEye)), 0.0), 48.0);
  vec3 rgb = min(uColor.rgb * (0.60 + diffuse) + vec3(specular), vec3(1.0));
  fragColor = vec4(rgb * uColor.a, uColor.a);
}
