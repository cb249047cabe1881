import { DEFAULT_VIEW_MODE, ValoError, parseFixedView, type LoopMode, type Node } from 'valo';
import {
  FBXLoadError,
  loadFBX,
  type Diagnostic,
  type DiagnosticLevel,
  type LoadInput,
  type LoadResult,
} from 'valo/fbx';
import { STAGE_EXAMPLES } from 'valo/stages';
import type { RenderJob, RenderOutcome } from 'valo/testing';
import { droppedFiles, sameOrigin } from './input';
import { ShaderLab } from './lab';
import { renderDiagnostics, renderTree, wireFolds } from './panels';
import { VIEW_MODES, Viewer, type ViewMode } from './viewer';

const $ = <T extends HTMLElement>(id: string) => document.getElementById(id) as T;
const canvas = $<HTMLCanvasElement>('view');
const params = new URLSearchParams(location.search);
const DEFAULT_SCENE = '/default/valo-default.fbx';

function setState(state: 'idle' | 'loading' | 'ready' | 'error'): void {
  document.body.dataset.state = state;
}

/** `?camera=px,py,pz,tx,ty,tz,fov` */

/** `?size=WxH`: a fixed drawing size, for repeatable screenshots. */
let size: [number, number] | null = null;
function setFixedSize(w: number, h: number): void {
  size = [w, h];
  document.body.classList.add('fixed-size');
  canvas.style.width = `${w}px`;
  canvas.style.height = `${h}px`;
}
const sizeParam = /^(\d+)x(\d+)$/.exec(params.get('size') ?? '');
if (sizeParam) setFixedSize(Number(sizeParam[1]), Number(sizeParam[2]));

let viewer: Viewer;
try {
  // ?core=wasm: the C++ twin draws the canvas; the TS core then renders nowhere visible.
  // ?compressTextures=1: colour maps block-compressed (lossy), in whichever core draws.
  const compressTextures = params.get('compressTextures') === '1';
  const wasm =
    params.get('core') === 'wasm'
      ? await (await import('./wasm-core')).WasmCore.create(canvas, { compressTextures })
      : undefined;
  viewer = new Viewer(
    canvas,
    wasm ? { wasm, renderCanvas: document.createElement('canvas'), compressTextures } : { compressTextures },
  );
  document.body.dataset.core = viewer.core;
  $('core').textContent = viewer.core === 'wasm' ? 'C++ core (wasm)' : 'TS core';
} catch (e) {
  setState('error');
  showError(e instanceof ValoError ? e.message : String(e), []);
  throw e;
}
viewer.fixed = parseFixedView(params.get('camera'));
const initialBackground = [...viewer.renderer.background] as [number, number, number, number];
const requestedMode = params.get('mode') as ViewMode | null;
if (requestedMode && VIEW_MODES.includes(requestedMode)) viewer.setMode(requestedMode);
// ?skinning=cpu|gpu: where skinned meshes deform, in place of the renderer's choice for the device.
const skinningParam = params.get('skinning');
if (skinningParam === 'cpu' || skinningParam === 'gpu') viewer.renderer.skinning = skinningParam;
const defaultSkinning = viewer.renderer.skinning;
// ?antialias=0: frames without multisampling (the default is multisampled, MSAA_SAMPLES a pixel).
if (params.get('antialias') === '0') viewer.renderer.antialias = false;
const defaultAntialias = viewer.renderer.antialias;
const bg = params.get('background');
if (bg && /^#?[0-9a-f]{6}$/i.test(bg)) setBackground(bg.startsWith('#') ? bg : `#${bg}`);

// ---- panels -------------------------------------------------------------------------
wireFolds(document);
// On a phone the model gets the screen: panels start folded.
if (matchMedia('(max-width: 700px)').matches) {
  for (const b of document.querySelectorAll('.fold')) b.setAttribute('aria-expanded', 'false');
}
const levels = new Set<DiagnosticLevel>(['error', 'warning']);
for (const box of $('filters').querySelectorAll<HTMLInputElement>('input')) {
  box.addEventListener('change', () => {
    if (box.checked) levels.add(box.value as DiagnosticLevel);
    else levels.delete(box.value as DiagnosticLevel);
    showDiagnostics();
  });
}
function showDiagnostics(): void {
  renderDiagnostics($('diagnostics'), viewer.result?.diagnostics.entries ?? [], levels);
}

function showScene(result: LoadResult): void {
  viewer.setContent(result);
  // One file: its root is the top of the tree (the scene node above it adds nothing).
  const top = result.scene.children.length === 1 ? result.scene.children[0]! : result.scene;
  const animated = new Set<Node>(result.scene.clips.flatMap((c) => c.transforms.map((t) => t.node)));
  renderTree($('tree'), top, {
    select: (n: Node) => viewer.frameNode(n),
    toggle: (n: Node, visible: boolean) => (n.visible = visible),
    animated,
  });
  showTimeline();
  showDiagnostics();
  const cams = $<HTMLSelectElement>('cameras');
  cams.replaceChildren(new Option('Orbit camera', ''));
  viewer.fileCameras().forEach((n, i) => cams.append(new Option(`Camera: ${n.name || i + 1}`, String(i))));
  cams.hidden = cams.options.length === 1;
}

let lastErrorDiagnostics: Diagnostic[] = [];
function showError(message: string, diagnostics: readonly Diagnostic[]): void {
  lastErrorDiagnostics = [...diagnostics];
  $('error-message').textContent = message;
  renderDiagnostics($('error-diagnostics'), diagnostics, new Set(['error', 'warning', 'info']));
  $('error').hidden = false;
}
$('error-close').addEventListener('click', () => ($('error').hidden = true));

// ---- loading ------------------------------------------------------------------------
let current: AbortController | null = null;
let readyPending = false;
/** A render job's own budgets (valo render --limit), for the loads it makes. */
let jobLimits: RenderJob['limits'];

async function load(input: LoadInput, what: string, baseUrl?: string): Promise<void> {
  current?.abort();
  const controller = new AbortController();
  current = controller;
  setState('loading');
  $('error').hidden = true;
  $('progress').hidden = false;
  $('progress-label').textContent = `Loading ${what}…`;
  $('progress-fill').style.width = '0%';
  try {
    const result = await loadFBX(input, {
      signal: controller.signal,
      ...(baseUrl ? { baseUrl } : {}),
      ...(jobLimits ? { limits: jobLimits } : {}),
      onProgress: (p) => ($('progress-fill').style.width = `${Math.round(p.fraction * 100)}%`),
    });
    if (current !== controller) return;
    showScene(result);
    readyPending = true; // 'ready' once this scene has been drawn
  } catch (e) {
    if (current !== controller) return;
    if (e instanceof ValoError && e.code === 'ABORTED') {
      setState(viewer.result ? 'ready' : 'error');
    } else {
      // The previous scene stays on screen; nothing is lost.
      setState('error');
      showError(
        e instanceof ValoError ? e.message : `Unexpected error: ${String(e)}`,
        e instanceof FBXLoadError ? e.diagnostics : [],
      );
      console.error(e);
    }
  } finally {
    if (current === controller) {
      current = null;
      $('progress').hidden = true;
    }
  }
}
$('cancel').addEventListener('click', () => current?.abort());

/** `?model=URL` (repeatable): models on this page's own origin only. */
async function loadUrls(urls: string[]): Promise<void> {
  const parsed = urls.map((u) => [u, sameOrigin(u)] as const);
  const bad = parsed.find(([, u]) => !u);
  if (bad) {
    setState('error');
    showError(`${bad[0]}: valo loads models from this page's own address only.`, []);
    return;
  }
  setState('loading');
  try {
    const files = await Promise.all(
      parsed.map(async ([, u]) => {
        const res = await fetch(u!);
        if (!res.ok)
          throw new ValoError('FETCH', `${u!.pathname}: the server answered ${res.status} ${res.statusText}.`);
        return { name: decodeURIComponent(u!.pathname.split('/').pop() || 'model.fbx'), data: await res.arrayBuffer() };
      }),
    );
    await load(files, files.map((f) => f.name).join(', '), new URL('.', parsed[0]![1]!).href);
  } catch (e) {
    setState('error');
    showError(e instanceof ValoError ? e.message : String(e), []);
  }
}

const STAGE_FILE = /\.(vert|tesc|tese|geom|frag|vs|fs|tcs|tes|gs)$/i;

function loadFiles(files: File[]): void {
  if (!files.length) return;
  // Stage files (dropped, say) go to the shader lab rather than the model loader.
  if (files.every((f) => STAGE_FILE.test(f.name))) {
    if (viewer.core === 'ts') void lab.loadFiles(files);
    return;
  }
  const models = files.filter((f) => /\.(fbx|zip)$/i.test(f.name));
  void load(files, models.map((f) => f.name).join(', ') || files[0]!.name);
}

// Drag and drop, anywhere on the page.
let dragDepth = 0;
window.addEventListener('dragenter', (e) => {
  e.preventDefault();
  dragDepth++;
  $('drop').hidden = false;
});
window.addEventListener('dragleave', () => {
  if (--dragDepth <= 0) $('drop').hidden = true;
});
window.addEventListener('dragover', (e) => e.preventDefault());
window.addEventListener('drop', async (e) => {
  e.preventDefault();
  dragDepth = 0;
  $('drop').hidden = true;
  if (e.dataTransfer) loadFiles(await droppedFiles(e.dataTransfer));
});
const picker = $<HTMLInputElement>('picker');
$('open').addEventListener('click', () => picker.click());
picker.addEventListener('change', () => {
  loadFiles([...(picker.files ?? [])]);
  picker.value = '';
});

// ---- render modes, stage sets and the shader lab --------------------------------------
const modeSelect = $<HTMLSelectElement>('mode');
const stageGroup = $<HTMLOptGroupElement>('stage-options');
for (const ex of STAGE_EXAMPLES) stageGroup.append(new Option(ex.label, `stages:${ex.id}`));
// Shown only while the lab's own files (edited mode shaders, loaded files, ?shader=) draw.
const customOption = new Option('Custom stages (shader lab)', 'stages:custom');
customOption.hidden = customOption.disabled = true;
stageGroup.append(customOption);

const lab = new ShaderLab(
  viewer,
  {
    root: $('lab'),
    fold: $<HTMLButtonElement>('lab-fold'),
    origin: $('lab-origin'),
    tabs: $('lab-tabs'),
    editors: $('lab-editors'),
    hint: $('lab-hint'),
    error: $('lab-error'),
    emulation: $('lab-emulation'),
    reset: $<HTMLButtonElement>('lab-reset'),
    load: $<HTMLButtonElement>('lab-load'),
    picker: $<HTMLInputElement>('lab-picker'),
  },
  () => syncModeMenu(),
  () =>
    modeSelect.querySelector<HTMLOptionElement>(`option[value="${viewer.getMode()}"]`)?.textContent ?? viewer.getMode(),
);
if (viewer.core === 'wasm') {
  stageGroup.disabled = true;
  lab.disable('The C++ core (?core=wasm) draws with its own mode shaders; stage files run on the TS core.');
}

/** The menu shows what draws: a stage set, or the mode. */
function syncModeMenu(): void {
  const custom = lab.running === 'stages:custom';
  customOption.hidden = customOption.disabled = !custom;
  modeSelect.value = lab.running ?? viewer.getMode();
}

/** A normal mode (its shaders again), or `stages:<id>`: an example set on the current lighting mode. */
function chooseMode(value: string): void {
  if (value.startsWith('stages:')) {
    const ex = STAGE_EXAMPLES.find((e) => `stages:${e.id}` === value);
    if (ex) lab.useExample(ex);
  } else if (VIEW_MODES.includes(value as ViewMode)) {
    viewer.setMode(value as ViewMode);
    lab.useMode();
  }
  syncModeMenu();
}
modeSelect.addEventListener('change', () => chooseMode(modeSelect.value));
/** `?stages=<id>`: an example stage set from the start. */
const requestedStages = params.get('stages');
if (requestedStages && viewer.core === 'ts') {
  if (STAGE_EXAMPLES.some((e) => e.id === requestedStages)) chooseMode(`stages:${requestedStages}`);
  else
    lab.message(
      `?stages=${requestedStages}: no such stage set; the examples are ${STAGE_EXAMPLES.map((e) => e.id).join(', ')}.`,
    );
}
syncModeMenu();

// ---- controls -----------------------------------------------------------------------
const overlay = $<HTMLInputElement>('overlay');
overlay.addEventListener('change', () => viewer.setOverlay(overlay.checked));
const grid = $<HTMLInputElement>('grid');
grid.addEventListener('change', () => viewer.setHelpersVisible(grid.checked));
// The key light's shadows: on, unless ?shadows=0, in either core.
const shadows = $<HTMLInputElement>('shadows');
shadows.checked = params.get('shadows') !== '0';
viewer.renderer.shadows = shadows.checked;
shadows.addEventListener('change', () => (viewer.renderer.shadows = shadows.checked));
const fly = $<HTMLInputElement>('fly');
fly.addEventListener('change', () => viewer.setFly(fly.checked));
$('reset').addEventListener('click', () => viewer.home());
$<HTMLSelectElement>('cameras').addEventListener('change', (e) => {
  const v = (e.target as HTMLSelectElement).value;
  const cam = v === '' ? null : viewer.fileCameras()[Number(v)];
  if (cam) viewer.useFileCamera(cam);
  else viewer.home();
});
$<HTMLInputElement>('ambient').addEventListener('input', (e) =>
  viewer.setAmbient(Number((e.target as HTMLInputElement).value)),
);
$<HTMLInputElement>('file-lights').addEventListener('change', (e) =>
  viewer.setFileLights((e.target as HTMLInputElement).checked),
);
$<HTMLInputElement>('background').addEventListener('input', (e) => setBackground((e.target as HTMLInputElement).value));
function setBackground(hex: string): void {
  const v = parseInt(hex.slice(1), 16);
  viewer.renderer.background = [((v >> 16) & 255) / 255, ((v >> 8) & 255) / 255, (v & 255) / 255, 1];
  $<HTMLInputElement>('background').value = hex;
}

// The key-light pad: the dot's place is the light's azimuth and elevation.
const pad = $('key-pad');
const dot = $('key-dot');
function placeKey(azimuth: number, elevation: number): void {
  viewer.setKeyLight(azimuth, elevation);
  const r = (1 - elevation / 90) * 0.5;
  dot.style.left = `${50 + Math.sin((azimuth * Math.PI) / 180) * r * 100}%`;
  dot.style.top = `${50 + Math.cos((azimuth * Math.PI) / 180) * r * 100}%`;
}
placeKey(40, 45);
pad.addEventListener('pointerdown', (e) => {
  pad.setPointerCapture(e.pointerId);
  const move = (ev: PointerEvent) => {
    const rect = pad.getBoundingClientRect();
    const x = (ev.clientX - rect.left) / rect.width - 0.5;
    const y = (ev.clientY - rect.top) / rect.height - 0.5;
    const r = Math.min(Math.hypot(x, y), 0.5);
    placeKey((Math.atan2(x, y) * 180) / Math.PI, 90 * (1 - r / 0.5));
  };
  move(e);
  pad.addEventListener('pointermove', move);
  pad.addEventListener('pointerup', () => pad.removeEventListener('pointermove', move), { once: true });
});

canvas.addEventListener('dblclick', (e) => viewer.focusAt(e.clientX, e.clientY));

function screenshot(): void {
  canvas.toBlob((blob) => {
    if (!blob) return;
    const a = document.createElement('a');
    a.href = URL.createObjectURL(blob);
    a.download = `${(viewer.result?.files[0]?.file ?? 'valo')
      .replace(/\.[^.]+$/, '')
      .split('/')
      .pop()}.png`;
    a.click();
    setTimeout(() => URL.revokeObjectURL(a.href), 1000);
  }, 'image/png');
}
$('shot').addEventListener('click', screenshot);
const help = $<HTMLDialogElement>('help-dialog');
$('help').addEventListener('click', () => help.showModal());

window.addEventListener('keydown', (e) => {
  const t = e.target;
  // The scrub bar keeps the page's keys (its arrows still move it); text and menus take their own.
  if (
    (t instanceof HTMLInputElement && t.type !== 'range') ||
    t instanceof HTMLSelectElement ||
    t instanceof HTMLTextAreaElement ||
    e.ctrlKey ||
    e.metaKey ||
    e.altKey
  )
    return;
  const k = e.key;
  if (k === '?') help.open ? help.close() : help.showModal();
  else if (k === 'f' || k === 'F') {
    fly.checked = !fly.checked;
    viewer.setFly(fly.checked);
  } else if ((k === 'r' || k === 'R') && !viewer.fly.enabled) viewer.home();
  else if (k === 'g' || k === 'G') {
    grid.checked = !grid.checked;
    viewer.setHelpersVisible(grid.checked);
  } else if (k === 'e' || k === 'E') {
    if (viewer.fly.enabled) return;
    overlay.checked = !overlay.checked;
    viewer.setOverlay(overlay.checked);
  } else if (k === ' ' && viewer.player) {
    // Space on a focused button would press it too.
    e.preventDefault();
    togglePlay();
  } else if (k === ',') stepFrame(-1);
  else if (k === '.') stepFrame(1);
  else if (k === 'b' || k === 'B') {
    bonesBox.checked = !bonesBox.checked;
    viewer.setBonesVisible(bonesBox.checked);
  } else if (k === 'p' || k === 'P') screenshot();
  else if (k === 'o' || k === 'O') picker.click();
  else if (k >= '1' && k <= '8') chooseMode(VIEW_MODES[Number(k) - 1]!);
});

// ---- the timeline -------------------------------------------------------------------
const timeline = $('timeline');
const clipSelect = $<HTMLSelectElement>('clip');
const scrub = $<HTMLInputElement>('scrub');
const playButton = $<HTMLButtonElement>('play');
const speedSelect = $<HTMLSelectElement>('speed');
const loopSelect = $<HTMLSelectElement>('loop');
const bonesBox = $<HTMLInputElement>('bones');
/** Interactive pages play a scene's clip as it arrives; fixed renders (?time=, ?ui=0, jobs) hold a pose. */
const autoplay = params.get('ui') !== '0' && params.get('jobs') !== '1' && params.get('autoplay') !== '0';
let urlPose: { clip?: string; time?: number } | null =
  params.has('clip') || params.has('time')
    ? {
        ...(params.get('clip') ? { clip: params.get('clip')! } : {}),
        ...(Number.isFinite(Number(params.get('time'))) && params.has('time')
          ? { time: Number(params.get('time')) }
          : {}),
      }
    : null;

/** The clip menu and the bar, for the scene just shown: hidden where it has no clips. */
function showTimeline(): void {
  const p = viewer.player;
  timeline.hidden = !p;
  if (!p) return;
  clipSelect.replaceChildren(...p.clips.map((c, i) => new Option(c.name || `clip ${i + 1}`, String(i))));
  p.loop = loopSelect.value as LoopMode;
  p.speed = Number(speedSelect.value);
  if (urlPose) {
    posePlayer(urlPose.clip, urlPose.time ?? 0);
    urlPose = null;
  } else if (autoplay) p.play();
  else p.stop();
  syncTimeline();
}

/** Holds `clip` (a name, or the current one) at `time` seconds from its start. */
function posePlayer(clip: string | undefined, time: number): boolean {
  const p = viewer.player;
  if (!p) return false;
  const c = clip === undefined ? p.clip : p.find(clip);
  if (!c) return false;
  p.play(c).pause();
  p.time = time;
  p.apply();
  syncTimeline();
  return true;
}

function syncTimeline(): void {
  const p = viewer.player;
  if (!p || !p.clip) return;
  clipSelect.value = String(p.clips.indexOf(p.clip));
  scrub.max = String(p.clip.duration);
  scrub.value = String(p.time);
  playButton.textContent = p.playing ? '❚❚' : '▶';
  playButton.setAttribute('aria-label', p.playing ? 'Pause' : 'Play');
  $('clock').textContent =
    `${p.time.toFixed(3)} s · frame ${p.frame} / ${Math.round(p.clip.duration * p.clip.frameRate)}`;
}

function togglePlay(): void {
  const p = viewer.player;
  if (!p) return;
  if (p.playing) p.pause();
  else p.play();
  syncTimeline();
}

/** One frame at the clip's frame rate, paused. */
function stepFrame(by: number): void {
  const p = viewer.player;
  if (!p?.clip) return;
  p.pause();
  p.time = Math.min(Math.max((p.frame + by) / p.clip.frameRate, 0), p.clip.duration);
  p.apply();
  syncTimeline();
}

clipSelect.addEventListener('change', () => {
  const p = viewer.player;
  if (!p) return;
  const playing = p.playing;
  p.play(Number(clipSelect.value));
  if (!playing) p.pause();
  p.apply();
  syncTimeline();
});
playButton.addEventListener('click', togglePlay);
$('step-back').addEventListener('click', () => stepFrame(-1));
$('step-forward').addEventListener('click', () => stepFrame(1));
scrub.addEventListener('input', () => {
  const p = viewer.player;
  if (!p) return;
  p.pause();
  p.time = Number(scrub.value);
  p.apply();
  syncTimeline();
});
speedSelect.addEventListener('change', () => viewer.player && (viewer.player.speed = Number(speedSelect.value)));
loopSelect.addEventListener('change', () => viewer.player && (viewer.player.loop = loopSelect.value as LoopMode));
bonesBox.addEventListener('change', () => viewer.setBonesVisible(bonesBox.checked));
if (params.get('bones') === '1') {
  bonesBox.checked = true;
  viewer.setBonesVisible(true);
}

// ---- the frame loop -----------------------------------------------------------------
function resize(): void {
  const dpr = size ? 1 : Math.min(window.devicePixelRatio || 1, 2);
  const w = size ? size[0] : canvas.clientWidth * dpr;
  const h = size ? size[1] : canvas.clientHeight * dpr;
  if (canvas.width !== w || canvas.height !== h) {
    canvas.width = w;
    canvas.height = h;
    viewer.renderer.setSize(w, h);
  }
}
window.addEventListener('resize', resize);
resize();

function formatBytes(n: number): string {
  return n < 1048576 ? `${(n / 1024).toFixed(0)} KiB` : `${(n / 1048576).toFixed(1)} MiB`;
}

let last = performance.now();
let avg = 0;
function frame(now: number): void {
  resize();
  let ms: number;
  try {
    ms = viewer.frame(Math.min((now - last) / 1000, 0.1));
    lab.drew();
  } catch (e) {
    // A stage set that linked alone but not for this scene's lights or maps: the lab says
    // so and the last stages that drew come back. Anything else is a bug, thrown as before.
    if (!lab.frameFailed(e)) throw e;
    requestAnimationFrame(frame);
    return;
  }
  last = now;
  avg = avg ? avg * 0.9 + ms * 0.1 : ms;
  const s = viewer.frameStats();
  $('stats').textContent =
    `${avg.toFixed(1)} ms · ${s.drawCalls} draws · ${s.triangles.toLocaleString()} triangles · ${formatBytes(s.gpuBytes)} GPU`;
  if (viewer.player?.playing) syncTimeline();
  if (readyPending) {
    readyPending = false;
    setState('ready');
  }
  requestAnimationFrame(frame);
}
requestAnimationFrame(frame);

if (params.get('grid') === '0') {
  grid.checked = false;
  viewer.setHelpersVisible(false);
}
// `ui=0`: only the picture (the command line and screenshot tests).
if (params.get('ui') === '0') document.body.classList.add('bare');
/** `?shader=URL` (repeatable): stage files linked in place of the mode's shaders. */
async function loadStages(urls: string[]): Promise<boolean> {
  if (!urls.length) return true;
  try {
    const files = await Promise.all(
      urls.map(async (u) => {
        const url = sameOrigin(u);
        if (!url) throw new ValoError('FETCH', `${u}: valo loads shader files from this page's own address only.`);
        const res = await fetch(url);
        if (!res.ok)
          throw new ValoError('FETCH', `${url.pathname}: the server answered ${res.status} ${res.statusText}.`);
        return { name: decodeURIComponent(url.pathname.split('/').pop() || 'shader'), source: await res.text() };
      }),
    );
    viewer.setStages(files);
    lab.adopt(files, files.map((f) => f.name).join(', '));
    syncModeMenu();
    return true;
  } catch (e) {
    setState('error');
    showError(e instanceof ValoError ? e.message : String(e), []);
    return false;
  }
}
const models = params.getAll('model');
// `?jobs=1`: nothing loads; the command line and valo/testing send renders to valo.render.
if (params.get('jobs') === '1') setState('idle');
else
  void loadStages(params.getAll('shader')).then(async (ok) => {
    if (ok) await loadUrls(models.length ? models : [DEFAULT_SCENE]);
  });

let jobs = Promise.resolve();
let lastJobScene = '';

/** Renders one job in this page, one at a time, and reads the frame back as the viewer draws it. */
function renderJob(job: RenderJob): Promise<RenderOutcome> {
  const run = jobs.then(async (): Promise<RenderOutcome> => {
    setFixedSize(job.width, job.height);
    resize();
    viewer.fixed = parseFixedView(job.camera ?? null);
    viewer.setMode(job.mode && VIEW_MODES.includes(job.mode as ViewMode) ? (job.mode as ViewMode) : DEFAULT_VIEW_MODE);
    if (job.background && /^#[0-9a-f]{6}$/i.test(job.background)) setBackground(job.background);
    else viewer.renderer.background = [...initialBackground];
    viewer.renderer.skinning = job.skinning ?? defaultSkinning;
    viewer.renderer.antialias = job.antialias ?? defaultAntialias;
    viewer.renderer.shadows = job.shadows ?? false;
    grid.checked = job.grid ?? false;
    viewer.setHelpersVisible(grid.checked);
    const errorOutcome = (): RenderOutcome => ({
      error: $('error-message').textContent ?? 'the model could not be loaded',
      diagnostics: lastErrorDiagnostics,
    });
    if (job.shaders?.length) {
      if (!(await loadStages(job.shaders))) return errorOutcome();
    } else if (viewer.renderer.stages) {
      viewer.setStages(null);
      lab.useMode();
    }
    // A sequence of frames of one scene loads it once.
    jobLimits = job.limits;
    const key = JSON.stringify([
      job.models ?? null,
      job.files?.map((f) => [f.name, f.base64]) ?? null,
      job.limits ?? null,
    ]);
    if (key === lastJobScene && viewer.result && document.body.dataset.state === 'ready') {
      // Already on screen.
    } else if (job.files?.length) {
      const files = job.files.map((f) => ({
        name: f.name,
        data: Uint8Array.from(atob(f.base64), (c) => c.charCodeAt(0)),
      }));
      await load(files, files.map((f) => f.name).join(', '));
    } else {
      await loadUrls(job.models?.length ? job.models : [DEFAULT_SCENE]);
    }
    if (document.body.dataset.state === 'error') {
      lastJobScene = '';
      return errorOutcome();
    }
    lastJobScene = key;
    // A clip and a time pose the scene through the player; without them it shows the pose the file stores.
    if (job.clip !== undefined || job.time !== undefined) {
      if (!viewer.player) return { error: 'the scene has no animation clips to pose', diagnostics: [] };
      if (!posePlayer(job.clip, job.time ?? 0))
        return {
          error: `no clip named "${job.clip}"; the scene has ${viewer.player.clips.map((c) => `"${c.name}"`).join(', ')}`,
          diagnostics: [],
        };
      readyPending = true;
    } else viewer.player?.stop();
    // Drawn once ('ready'), then once more, and read from the drawing buffer itself.
    await new Promise<void>((r) => {
      const wait = () => (document.body.dataset.state === 'ready' ? r() : requestAnimationFrame(wait));
      wait();
    });
    await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
    return { png: canvas.toDataURL('image/png') };
  });
  jobs = run.then(
    () => undefined,
    () => undefined,
  );
  return run;
}

/** For tests and the command line: the page's viewer, its loader and one render at a time. */
(window as unknown as { valo: { viewer: Viewer; load: typeof load; render: typeof renderJob } }).valo = {
  viewer,
  load,
  render: renderJob,
};
