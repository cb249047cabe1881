// Render modes; the core defines MODE as one of these.
#define MODE_PHONG 0
#define MODE_GOURAUD 1
#define MODE_BLINN 2
#define MODE_UNLIT 3
#define MODE_NORMALS 4
#define MODE_UV 5
