// PN triangles (Vlachos, Peters, Boyd and Mitchell, 2001): each flat triangle becomes a
// cubic Bézier patch through its corners, bulging along their normals, so a low-poly
// mesh looks smooth. The seven inner control points and three edge normals are computed
// once per patch, by invocation 0.
layout(vertices = 3) out;

in vec3 vWorldPosition[];
in vec3 vNormal[];
in vec2 vUv[];
in vec4 vColor[];

out vec3 tPosition[];
out vec3 tNormal[];
out vec2 tUv[];
out vec4 tColor[];

patch out vec3 pB210;
patch out vec3 pB120;
patch out vec3 pB021;
patch out vec3 pB012;
patch out vec3 pB102;
patch out vec3 pB201;
patch out vec3 pB111;
patch out vec3 pN110;
patch out vec3 pN011;
patch out vec3 pN101;

const float LEVEL = 5.0;

// The control point a third of the way from pi to pj, projected onto pi's tangent plane.
vec3 edgePoint(vec3 pi, vec3 pj, vec3 ni) {
  return (2.0 * pi + pj - dot(pj - pi, ni) * ni) / 3.0;
}

// The mid-edge normal, mirrored about the plane perpendicular to the edge.
vec3 edgeNormal(vec3 pi, vec3 pj, vec3 ni, vec3 nj) {
  vec3 d = pj - pi;
  float len2 = max(dot(d, d), 1e-12);
  vec3 n = ni + nj - 2.0 * dot(d, ni + nj) / len2 * d;
  return length(n) > 1e-6 ? normalize(n) : normalize(ni + nj);
}

void main() {
  tPosition[gl_InvocationID] = vWorldPosition[gl_InvocationID];
  tNormal[gl_InvocationID] = normalize(vNormal[gl_InvocationID]);
  tUv[gl_InvocationID] = vUv[gl_InvocationID];
  tColor[gl_InvocationID] = vColor[gl_InvocationID];
  gl_out[gl_InvocationID].gl_Position = gl_in[gl_InvocationID].gl_Position;
  if (gl_InvocationID == 0) {
    vec3 p0 = vWorldPosition[0];
    vec3 p1 = vWorldPosition[1];
    vec3 p2 = vWorldPosition[2];
    vec3 n0 = normalize(vNormal[0]);
    vec3 n1 = normalize(vNormal[1]);
    vec3 n2 = normalize(vNormal[2]);
    pB210 = edgePoint(p0, p1, n0);
    pB120 = edgePoint(p1, p0, n1);
    pB021 = edgePoint(p1, p2, n1);
    pB012 = edgePoint(p2, p1, n2);
    pB102 = edgePoint(p2, p0, n2);
    pB201 = edgePoint(p0, p2, n0);
    vec3 e = (pB210 + pB120 + pB021 + pB012 + pB102 + pB201) / 6.0;
    vec3 c = (p0 + p1 + p2) / 3.0;
    pB111 = e + (e - c) * 0.5;
    pN110 = edgeNormal(p0, p1, n0, n1);
    pN011 = edgeNormal(p1, p2, n1, n2);
    pN101 = edgeNormal(p2, p0, n2, n0);
    gl_TessLevelOuter[0] = LEVEL;
    gl_TessLevelOuter[1] = LEVEL;
    gl_TessLevelOuter[2] = LEVEL;
    gl_TessLevelInner[0] = LEVEL;
  }
}
