// Exploded view: every triangle moves out along its face normal.
#include "frame.glsl"

layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;

in vec3 gsPosition[];
in vec3 gsNormal[];
in vec2 gsUv[];
in vec4 gsColor[];

out vec3 vWorldPosition;
out vec3 vNormal;
out vec2 vUv;
out vec4 vColor;

const float DISTANCE = 0.15;

void main() {
  vec3 face = cross(gsPosition[1] - gsPosition[0], gsPosition[2] - gsPosition[0]);
  vec3 offset = length(face) > 0.0 ? normalize(face) * DISTANCE : vec3(0.0);
  for (int i = 0; i < 3; i++) {
    vWorldPosition = gsPosition[i] + offset;
    vNormal = gsNormal[i];
    vUv = gsUv[i];
    vColor = gsColor[i];
    gl_Position = snapToSubpixel(uProjection * uView * vec4(vWorldPosition, 1.0));
    EmitVertex();
  }
  EndPrimitive();
}
