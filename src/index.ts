/**
 * valo's core: the WebGL2 layer (gl/), images (image/), the scene (scene/) and the renderer (render/). FBX loading (valo/fbx), stage emulation (valo/stages), the .valo format (valo/format) and screenshot tests (valo/testing) are entry points of their own, so an app pays only for what it imports.
 *
 * @module valo
 */
export { ValoError, ShaderError, type ShaderStage, type ShaderErrorDetails } from './errors.js';

export {
  GLContext,
  type GLCapabilities,
  type GLResource,
  type ContextOptions,
  type CanvasLike,
  type BlockBytes,
  useBlockFlattening,
} from './gl/context.js';
export {
  blockFlattening,
  flattenBlocks,
  type BlockFlattening,
  type FlatProgram,
  type FlatBlock,
  type FlatMember,
} from './gl/flat-blocks.js';
export { StateCache, type Capability } from './gl/state.js';
export { type GLStats } from './gl/stats.js';
export {
  Program,
  WEBGL2_PROLOGUE,
  fileStages,
  checkStageFiles,
  type GPUProgram,
  type ProgramDraw,
  type ProgramFactory,
  plainProgram,
  type ProgramOptions,
  type ProgramInfo,
  type AttributeInfo,
  type UniformInfo,
  type UniformBlockInfo,
  type SamplerInfo,
  type UniformValue,
} from './gl/program.js';
export {
  stageFromFileName,
  assembleSource,
  parseShaderLog,
  type ShaderFile,
  type AssembledSource,
} from './gl/shader-source.js';
export { Buffer, type BufferKind, type BufferUsage, type BufferOptions } from './gl/buffer.js';
export { VertexArray, type VertexLayout, type VertexAttribute, type AttributeType } from './gl/vertex-array.js';
export {
  Texture,
  canCompress,
  type BlockCaps,
  type BlockFormat,
  type EncodeOptions,
  type TextureEncoder,
  type TextureOptions,
  type TextureBlocks,
  type Wrap,
  type Filter,
} from './gl/texture.js';
export {
  isRawImage,
  imageSize,
  toRawImage,
  downscaleRaw,
  type ImageSource,
  type RawImage,
  type ColorSpace,
} from './gl/image-source.js';
export { decodeImage, sniffImageFormat, type ImageFormat } from './image/decode.js';
export { checkImageSize, declaredImageSize } from './image/image-size.js';
export { decodeTGA } from './image/tga.js';
export { blockFormatOn, encodeTexture, encodeTextureSync } from './image/compress.js';
export { Framebuffer, readPixels, type FramebufferOptions } from './gl/framebuffer.js';

export { Node, type NodeOptions } from './scene/node.js';
export {
  composeRig,
  plainState,
  rootState,
  eulerMatrix,
  type RigState,
  type TransformRig,
} from './scene/transform-rig.js';
export {
  AnimationCurve,
  curveFromKeys,
  INTERPOLATIONS,
  type CurveKeys,
  type Extrapolation,
  type ExtrapolationMode,
  type Interpolation,
} from './scene/curve.js';
export {
  Clip,
  sampleClip,
  poseScene,
  applyPoseValues,
  type ClipPose,
  type CurveTriple,
  type TransformTrack,
  type WeightTrack,
  type LightTrack,
  type CameraTrack,
  type RotationInterpolation,
} from './scene/clip.js';
export { AnimationPlayer, type AnimationPlayerOptions, type LoopMode } from './scene/animation-player.js';
export { deformMesh, deformAll, makeDeformable, isDeformable, boneMatrices } from './scene/deform.js';
export { Scene } from './scene/scene.js';
export {
  Geometry,
  ATTRIBUTE_LOCATIONS,
  makeIndices,
  type GeometryAttributes,
  type GeometryOptions,
  type AttributeName,
} from './scene/geometry.js';
export { Mesh, type Submesh, type Skin, type SkinningMethod, type MorphTarget } from './scene/mesh.js';
export { Material, TextureSource, type MaterialOptions, type MaterialMaps, type RGB } from './scene/material.js';
export { AmbientLight, DirectionalLight, PointLight, SpotLight, type Light, type Attenuation } from './scene/light.js';
export { Camera, type CameraOptions, type Projection, type Ray } from './scene/camera.js';
export { OrbitControls, pointOnTargetPlane, type OrbitOptions } from './scene/orbit-controls.js';
export { FlyControls, type FlyOptions } from './scene/fly-controls.js';
export { createSphere, createBox, createPlane } from './scene/primitives.js';
export {
  viewerLights,
  withViewerLights,
  aimKeyLight,
  parseFixedView,
  applyFixedView,
  frameHome,
  frameBounds,
  createHelpers,
  CATCHER_DROP,
  createShadowCatcher,
  VIEWER_LIGHTS,
  type FixedView,
} from './scene/staging.js';
export {
  type Bounds,
  emptyBounds,
  isEmptyBounds,
  expandBounds,
  unionBounds,
  transformBounds,
  boundsCenter,
  boundsRadius,
} from './scene/bounds.js';

export {
  Renderer,
  type RendererOptions,
  type RenderStats,
  type DrawRecord,
  type LightCounts,
} from './render/renderer.js';
export { gpuSkinnable, type SkinningPath } from './render/skinning.js';
export type { Releasable } from './render/resources.js';
export { DEFAULT_VIEW_MODE, LIGHTING_MODES, type LightingMode } from './render/modes.js';
export { SHADOW_MAP_SIZE, shadowMaps, type ShadowMaps } from './render/shadows.js';
export { MAX_LIGHTS } from './render/frame-uniforms.js';
export { frustumFromMatrix, boundsInFrustum } from './render/frustum.js';
export { pick, type PickHit } from './scene/pick.js';
export { buildMipChain } from './image/mipmaps.js';
export { blockByteLength, blockFormatFor, encodeBlocks, encodeBlocksAsync } from './image/bc.js';
export { SHADER_FILES, shaderFile } from './render/shader-library.js';
export { DEFAULT_LIMITS, LIMIT_NAMES, LimitError, resolveLimits, type Limits } from './limits.js';
