// Render modes; the core defines MODE as one of these.
#define MODE_PHONG 0
#define MODE_GOURAUD 1
#define MODE_BLINN 2
#define MODE_UNLIT 3
#define MODE_NORMALS 4
#define MODE_UV 5
// three.js's MeshPhongMaterial: ambient and Lambert diffuse times the textured diffuse, and
// its energy-normalised Blinn-Phong specular with Schlick's Fresnel (lighting.glsl).
#define MODE_THREE 6

// What the mesh program carries from vertex to fragment: UVs only where a map or the UV
// mode reads them, colours only for meshes that have them (the core defines
// VERTEX_COLORS per mesh). Every varying costs each triangle's setup, which small
// triangles on a software rasteriser feel.
#ifndef MAPS
#define MAPS 0
#endif
// Per program too, rather than uniforms: software rasterisers run both sides of a branch on
// a uniform. DOUBLE_SIDED per material (back faces lit from their own side), ORTHOGRAPHIC
// per camera, SRGB_OUTPUT per renderer (encode the frame as sRGB; lighting is linear).
#ifndef DOUBLE_SIDED
#define DOUBLE_SIDED 0
#endif
#ifndef ORTHOGRAPHIC
#define ORTHOGRAPHIC 0
#endif
#ifndef SRGB_OUTPUT
#define SRGB_OUTPUT 1
#endif
#ifndef VERTEX_COLORS
#define VERTEX_COLORS 1
#endif
#define MESH_UVS (MAPS != 0 || MODE == MODE_UV)
// With MATERIAL_VARYINGS the material's colours go from mesh.vert to mesh.frag flat:
// SwiftShader paid 15% of a two-light Phong fragment to read the uniforms there, and a
// flat value costs only each triangle's setup. The core defines it for its own mesh
// program; mesh.frag under other stages (which need not write them) reads the uniforms.
#ifndef MATERIAL_VARYINGS
#define MATERIAL_VARYINGS 0
#endif
// With LIGHT_VARYINGS (Phong and Blinn, up to 2 directional, 2 point and 1 spot light)
// mesh.vert copies the frame's lights, eye and ambient light flat to mesh.frag: reading the
// Frame block once a fragment cost SwiftShader 30% of a two-light Phong fragment. The core
// defines it where the varyings fit the device's (src/render/renderer.ts, lightVaryings).
#ifndef LIGHT_VARYINGS
#define LIGHT_VARYINGS 0
#endif
// SHADOWS: the frame's shadowed light, whose map this program reads (shadow.glsl): 0 none,
// 1 directional light 0, 2 spot light 0 (the renderer puts the casting light first).
// SHADOW_CATCHER: the material shows only the shadow on it. Both per program.
#ifndef SHADOWS
#define SHADOWS 0
#endif
#ifndef SHADOW_CATCHER
#define SHADOW_CATCHER 0
#endif
#if LIGHT_VARYINGS && (NUM_DIRECTIONAL > 2 || NUM_POINT > 2 || NUM_SPOT > 1)
#error LIGHT_VARYINGS carries at most 2 directional, 2 point and 1 spot light
#endif
