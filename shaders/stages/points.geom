// Triangles to points (the original engine's figure 10): each triangle gives its three
// corners as points, shaded as the surface would be there.
#include "frame.glsl"

layout(triangles) in;
layout(points, max_vertices = 3) out;

in vec3 gsPosition[];
in vec3 gsNormal[];
in vec2 gsUv[];
in vec4 gsColor[];

out vec3 vWorldPosition;
out vec3 vNormal;
out vec2 vUv;
out vec4 vColor;

void main() {
  for (int i = 0; i < 3; i++) {
    vWorldPosition = gsPosition[i];
    vNormal = gsNormal[i];
    vUv = gsUv[i];
    vColor = gsColor[i];
    gl_PointSize = 4.0;
    gl_Position = snapToSubpixel(uProjection * uView * vec4(gsPosition[i], 1.0));
    EmitVertex();
    EndPrimitive();
  }
}
