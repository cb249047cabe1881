// Render modes; the core defines MODE as one of these.
#define MODE_PHONG 0
#define MODE_GOURAUD 1
#define MODE_BLINN 2
#define MODE_UNLIT 3
#define MODE_NORMALS 4
#define MODE_UV 5

// What the mesh program carries from vertex to fragment: UVs only where a map or the UV
// mode reads them, colours only for meshes that have them (the core defines
// VERTEX_COLORS per mesh). Every varying costs each triangle's setup, which small
// triangles on a software rasteriser feel.
#ifndef MAPS
#define MAPS 0
#endif
#ifndef VERTEX_COLORS
#define VERTEX_COLORS 1
#endif
#define MESH_UVS (MAPS != 0 || MODE == MODE_UV)
