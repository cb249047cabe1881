// The example stage sets in shaders/stages/, as the viewer's render-mode menu, the
// parity suite and `--shaders` name them. Paths are relative to shaders/.
export interface StageExample {
  id: string;
  label: string;
  files: readonly string[];
}

export const STAGE_EXAMPLES: readonly StageExample[] = [
  {
    id: 'pn-triangles',
    label: 'PN triangles (tessellation)',
    files: ['stages/world.vert', 'stages/pn-triangles.tesc', 'stages/pn-triangles.tese', 'mesh.frag'],
  },
  {
    id: 'displacement',
    label: 'Height displacement (tessellation)',
    files: ['stages/world.vert', 'stages/displace.tesc', 'stages/displace.tese', 'mesh.frag'],
  },
  {
    id: 'quad-patch',
    label: 'Subdivided quad patch (tessellation)',
    files: ['stages/world.vert', 'stages/quad-patch.tesc', 'stages/quad-patch.tese', 'stages/quad-patch.frag'],
  },
  {
    id: 'normals',
    label: 'Face and vertex normals (geometry)',
    files: ['stages/to-geometry.vert', 'stages/normals.geom', 'stages/normals.frag'],
  },
  {
    id: 'explode',
    label: 'Exploded view (geometry)',
    files: ['stages/to-geometry.vert', 'stages/explode.geom', 'mesh.frag'],
  },
  {
    id: 'points',
    label: 'Triangles to points (geometry)',
    files: ['stages/to-geometry.vert', 'stages/points.geom', 'mesh.frag'],
  },
];
