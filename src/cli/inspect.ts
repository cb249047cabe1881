import { basename } from 'node:path';
import { ValoError } from '../errors.js';
import { AnimationPlayer } from '../scene/animation-player.js';
import type { LoadOptions, LoadResult } from '../fbx/index.js';
import { loadFile } from '../node/load-file.js';

export interface InspectSummary {
  file: string;
  format: string;
  version: number;
  exporter: string;
  upAxis: string;
  unitScale: number;
  nodes: number;
  meshes: { name: string; vertices: number; triangles: number; submeshes: number }[];
  triangles: number;
  vertices: number;
  materials: number;
  textures: { name: string; status: string }[];
  /** The file's animation stacks: name, duration in seconds, frames per second, animated properties. */
  clips: { name: string; duration: number; frameRate: number; channels: number }[];
  /** World bounds in valo's Y-up frame, of the pose the file stores or, with `pose`, of that pose. */
  bounds: { min: number[]; max: number[] };
  /** The clip and time (seconds from its start) the scene was posed at, where one was asked for. */
  pose?: { clip: string; time: number; frame: number };
  diagnostics: { level: string; code: string; message: string }[];
}

/** Which clip (a name or part of one; the file's active clip without one) at which time to pose before measuring. */
export interface InspectPose {
  clip?: string;
  time?: number;
}

export async function inspectFile(
  path: string,
  pose?: InspectPose,
  load: Pick<LoadOptions, 'limits' | 'timeoutMs'> = {},
): Promise<{ summary: InspectSummary; result: LoadResult }> {
  const result = await loadFile(path, { ...load, decodeImages: false });
  const f = result.files[0]!;
  let posed: InspectSummary['pose'];
  if (pose) {
    const clips = result.scene.clips;
    if (!clips.length)
      throw new ValoError('ANIMATION_CLIP', `${basename(path)}: the file has no animation clips to pose.`);
    const player = new AnimationPlayer(result.scene, clips, { deform: true });
    const clip =
      pose.clip !== undefined ? player.find(pose.clip) : (player.find(f.info.activeClip ?? '') ?? player.clip);
    if (!clip)
      throw new ValoError(
        'ANIMATION_CLIP',
        `${basename(path)}: no clip named "${pose.clip}"; its clips are ${clips.map((c) => `"${c.name}"`).join(', ')}.`,
      );
    player.play(clip).pause();
    player.loop = 'once';
    player.time = pose.time ?? 0;
    player.apply();
    posed = { clip: clip.name, time: player.time, frame: player.frame };
  }
  const meshes: InspectSummary['meshes'] = [];
  const materials = new Set<unknown>();
  let nodes = 0;
  result.scene.traverse((n) => {
    if (n !== result.scene && n !== f.root) nodes++;
    if (n.mesh) {
      meshes.push({
        name: n.mesh.name,
        vertices: n.mesh.geometry.vertexCount,
        triangles: n.mesh.geometry.triangleCount,
        submeshes: n.mesh.submeshes.length,
      });
      for (const m of n.mesh.materials) materials.add(m);
    }
  });
  const b = result.scene.bounds();
  const finite = (v: Float32Array | number[]) => Array.from(v, (x) => (Number.isFinite(x) ? +x.toPrecision(7) : 0));
  const summary: InspectSummary = {
    file: path,
    format: f.info.format,
    version: f.info.version,
    exporter: f.info.exporter,
    upAxis: `${f.info.axes.upSign < 0 ? '-' : '+'}${f.info.axes.up.toUpperCase()}`,
    unitScale: f.info.unitScale,
    nodes,
    meshes,
    triangles: meshes.reduce((n, m) => n + m.triangles, 0),
    vertices: meshes.reduce((n, m) => n + m.vertices, 0),
    materials: materials.size,
    textures: f.textures.map((t) => ({ name: t.name, status: t.status })),
    clips: f.info.clips.map((c) => ({
      name: c.name,
      duration: +c.duration.toPrecision(7),
      frameRate: +c.frameRate.toPrecision(7),
      channels: c.channels,
    })),
    bounds: { min: finite(b.min as Float32Array), max: finite(b.max as Float32Array) },
    ...(posed ? { pose: posed } : {}),
    diagnostics: result.diagnostics.entries.map((d) => ({
      level: d.level,
      code: d.code,
      message: d.subject ? `${d.subject}: ${d.message}` : d.message,
    })),
  };
  return { summary, result };
}

export function formatSummary(s: InspectSummary): string {
  const lines = [
    `${s.file}`,
    `  ${s.format === 'valo' ? '.valo' : `${s.format} FBX`} ${s.version}, exported by ${s.exporter || 'an unknown tool'}`,
    `  up axis ${s.upAxis}, 1 unit = ${s.unitScale} cm`,
    `  ${s.nodes} nodes, ${s.meshes.length} meshes, ${s.materials} materials, ${s.triangles} triangles, ${s.vertices} vertices`,
    `  bounds (Y-up${s.pose ? `, posed at ${s.pose.time} s of "${s.pose.clip}", frame ${s.pose.frame}` : ''}) [${s.bounds.min.join(', ')}] to [${s.bounds.max.join(', ')}]`,
  ];
  if (s.meshes.length) {
    lines.push('  meshes:');
    for (const m of s.meshes.slice(0, 50))
      lines.push(`    ${m.name}: ${m.vertices} vertices, ${m.triangles} triangles, ${m.submeshes} submesh(es)`);
    if (s.meshes.length > 50) lines.push(`    … ${s.meshes.length - 50} more`);
  }
  if (s.textures.length) {
    lines.push('  textures:');
    for (const t of s.textures) lines.push(`    ${t.name}: ${t.status}`);
  }
  if (s.clips.length) {
    lines.push('  clips:');
    for (const c of s.clips)
      lines.push(`    ${c.name}: ${c.duration} s at ${c.frameRate} fps, ${c.channels} animated properties`);
  }
  const notable = s.diagnostics.filter((d) => d.level !== 'info');
  lines.push(`  diagnostics: ${s.diagnostics.length} (${notable.length} warnings or errors)`);
  for (const d of s.diagnostics) lines.push(`    ${d.level.padEnd(7)} ${d.code}: ${d.message}`);
  return lines.join('\n');
}
