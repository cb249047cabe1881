// The shadow pass (src/render/shadows.ts): mesh.vert places the casters as the light sees
// them, and only their depth is kept.
void main() {}
