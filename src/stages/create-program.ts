// The program factory: a plain Program where the context runs every stage the files need,
// else the stages run by emulation (pipeline.ts). It sits above gl/, as PicoGL's
// createProgram and three.js's WebGLPrograms sit above their program objects, so the GL
// layer knows nothing of emulation: a bundle that links programs with gl/ alone carries no
// GLSL parser.
import type { GLCapabilities, GLContext } from '../gl/context.js';
import { Program, checkStageFiles, fileStages, type GPUProgram, type ProgramOptions } from '../gl/program.js';
import { ShaderError, type ShaderStage } from '../errors.js';
import type { ShaderFile } from '../gl/shader-source.js';
import { StagePipeline } from './pipeline.js';

/** Whether the context lacks a stage that the files need. */
export function needsEmulation(
  caps: Pick<GLCapabilities, 'tessellation' | 'geometry'>,
  stages: readonly ShaderStage[],
): boolean {
  return stages.some(
    (s) =>
      ((s === 'tess-control' || s === 'tess-evaluation') && !caps.tessellation) || (s === 'geometry' && !caps.geometry),
  );
}

/** A program for the files, not yet compiled: a Program, or a StagePipeline where stages need emulation. */
export function createProgram(ctx: GLContext, files: readonly ShaderFile[], options: ProgramOptions = {}): GPUProgram {
  const stages = fileStages(files);
  const label = options.label ?? files.map((f) => f.name).join('+');
  checkStageFiles(label, stages);
  if (!needsEmulation(ctx.caps, stages)) return new Program(ctx, files, options);
  if (!ctx.caps.transformFeedback) {
    // The emulation captures each pass's outputs with transform feedback.
    const i = stages.findIndex((s) => s !== 'vertex' && s !== 'fragment');
    throw new ShaderError(
      'FEATURE_UNSUPPORTED',
      `${files[i]!.name}: ${stages[i]} stages run by emulation through transform feedback, which this context lacks (headless-gl's WebGL2 links no program that captures outputs); render stage files with the chromium engine (valo render --engine chromium).`,
      { stage: stages[i]!, file: files[i]!.name, line: 0, log: '' },
    );
  }
  return new StagePipeline(ctx, files, options);
}

/** Creates, compiles, links and checks at once. */
export function linkProgram(ctx: GLContext, files: readonly ShaderFile[], options?: ProgramOptions): GPUProgram {
  const p = createProgram(ctx, files, options);
  try {
    p.compile();
    p.check();
  } catch (e) {
    p.dispose();
    throw e;
  }
  return p;
}

/** Creates a program and waits for the driver without blocking, where it allows. */
export async function linkProgramAsync(
  ctx: GLContext,
  files: readonly ShaderFile[],
  options?: ProgramOptions,
): Promise<GPUProgram> {
  const p = createProgram(ctx, files, options);
  try {
    p.compile();
    await p.ready();
    p.check();
  } catch (e) {
    p.dispose();
    throw e;
  }
  return p;
}
