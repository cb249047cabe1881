// The stress scene: the default scene's objects repeated 500 times as separate nodes.
import { buildFBX, type BuildNode } from '../../src/fbx/fbx-build.ts';
import { defaultScene } from '../../scripts/default-scene.ts';

export function stressScene(copies = 500): Uint8Array {
  const base = defaultScene();
  const scenario = base.nodes[0]!;
  const objects = (scenario.children ?? []).filter((n) => n.mesh || n.children?.some((c) => c.mesh));
  const side = Math.ceil(Math.sqrt(copies));
  const nodes: BuildNode[] = [];
  for (let i = 0; i < copies; i++) {
    const x = (i % side) * 9 - side * 4.5;
    const y = Math.floor(i / side) * 9 - side * 4.5;
    nodes.push({
      name: `Block ${i}`,
      translation: [x, y, 0],
      children: objects.map((o) => ({ ...o, name: `${o.name} ${i}` })),
    });
  }
  const lights = (scenario.children ?? []).filter((n) => n.light);
  return buildFBX({ ...base, nodes: [{ name: 'Stress', children: [...nodes, ...lights] }] });
}
