// Normal visualiser: the triangle as it is, then a thin strip along each vertex normal
// (cyan) and one along the face normal from the centroid (yellow), facing the camera.
#include "frame.glsl"

layout(triangles) in;
layout(triangle_strip, max_vertices = 19) out;

in vec3 gsPosition[];
in vec3 gsNormal[];
in vec2 gsUv[];
in vec4 gsColor[];

out vec3 vWorldPosition;
out vec3 vNormal;
out vec2 vUv;
out vec4 vColor;
// 0 for the lit surface, 1 for the normals, drawn in vColor as they are.
out float vMarker;

const float LENGTH = 0.12;
const float WIDTH = 0.008;

void corner(vec3 p, vec3 n, vec2 uv, vec4 color, float marker) {
  vWorldPosition = p;
  vNormal = n;
  vUv = uv;
  vColor = color;
  vMarker = marker;
  gl_Position = snapToSubpixel(uProjection * uView * vec4(p, 1.0));
  EmitVertex();
}

void needle(vec3 from, vec3 dir, vec4 color) {
  vec3 toEye = uCameraPosition.xyz - from;
  vec3 side = cross(dir, toEye);
  side = length(side) > 1e-6 ? normalize(side) * WIDTH : vec3(0.0);
  vec3 to = from + dir * LENGTH;
  corner(from - side, dir, vec2(0.0), color, 1.0);
  corner(from + side, dir, vec2(0.0), color, 1.0);
  corner(to - side, dir, vec2(0.0), color, 1.0);
  corner(to + side, dir, vec2(0.0), color, 1.0);
  EndPrimitive();
}

void main() {
  for (int i = 0; i < 3; i++) corner(gsPosition[i], gsNormal[i], gsUv[i], gsColor[i], 0.0);
  EndPrimitive();
  for (int i = 0; i < 3; i++) needle(gsPosition[i], normalize(gsNormal[i]), vec4(0.1, 0.85, 1.0, 1.0));
  vec3 face = cross(gsPosition[1] - gsPosition[0], gsPosition[2] - gsPosition[0]);
  if (length(face) > 0.0) needle((gsPosition[0] + gsPosition[1] + gsPosition[2]) / 3.0, normalize(face), vec4(1.0, 0.85, 0.1, 1.0));
}
