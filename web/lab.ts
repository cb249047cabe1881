import { ShaderError, ValoError, shaderFile, stageFromFileName, type ShaderFile } from 'valo';
import { stageFile, type StageExample } from 'valo/stages';
import type { Viewer } from './viewer';

/** How long the lab waits after the last keystroke before it links the edited files. */
export const LAB_DELAY_MS = 400;
/** The editor's line height in CSS pixels; style.css's `.lab .editor` uses the same. */
const LINE_PX = 16;
const PAD_PX = 6;

/** An example's files as setStages wants them: named by their base name, as includes and errors name them. */
export function exampleFiles(example: StageExample): ShaderFile[] {
  return example.files.map((path) => ({ name: baseName(path), source: stageFile(path).source }));
}

/** The render modes' own shaders, which the lab shows while a normal mode draws. */
export function modeFiles(): ShaderFile[] {
  return ['mesh.vert', 'mesh.frag'].map((p) => ({ name: p, source: shaderFile(p).source }));
}

const baseName = (path: string) => path.slice(path.lastIndexOf('/') + 1);

function stageOf(name: string): string {
  try {
    return stageFromFileName(name);
  } catch {
    return 'unknown stage';
  }
}

/** Where the lab's files came from, which is also what Reset goes back to. */
type Origin =
  | { kind: 'mode' }
  | { kind: 'example'; example: StageExample }
  | { kind: 'files'; label: string; files: ShaderFile[]; fromMode: boolean };

interface Editor {
  tab: HTMLButtonElement;
  pane: HTMLElement;
  text: HTMLTextAreaElement;
  gutter: HTMLElement;
  band: HTMLElement;
  lines: number;
}

export interface LabElements {
  root: HTMLElement;
  fold: HTMLButtonElement;
  origin: HTMLElement;
  tabs: HTMLElement;
  editors: HTMLElement;
  hint: HTMLElement;
  error: HTMLElement;
  emulation: HTMLElement;
  reset: HTMLButtonElement;
  load: HTMLButtonElement;
  picker: HTMLInputElement;
}

/**
 * The shader lab: the program's stage files in tabs, each in a plain textarea with a line
 * gutter; edits link live (after LAB_DELAY_MS), errors go under the editor with their line
 * marked, and until files link the previous ones stay on screen.
 */
export class ShaderLab {
  /** What the renderer draws with: `stages:<id>`, `stages:custom`, or null for the mode's shaders. */
  running: string | null = null;
  private origin: Origin = { kind: 'mode' };
  private files: ShaderFile[] = [];
  private editors: Editor[] = [];
  private active = 0;
  private timer: ReturnType<typeof setTimeout> | undefined;
  /** The stage files of the last frame drawn without error, to fall back on. */
  private lastDrawn: readonly ShaderFile[] | null = null;
  private lastDrawnRunning: string | null = null;
  /** Whether the editor's files are the ones drawing. */
  private linked = true;
  private disabled: string | null = null;

  constructor(
    private readonly viewer: Viewer,
    private readonly el: LabElements,
    /** Called whenever `running` may have changed, so the page can update its menu. */
    private readonly changed: () => void,
    private readonly modeLabel: () => string,
  ) {
    el.reset.addEventListener('click', () => this.reset());
    el.load.addEventListener('click', () => el.picker.click());
    el.picker.addEventListener('change', () => {
      const list = [...(el.picker.files ?? [])];
      el.picker.value = '';
      void this.loadFiles(list);
    });
    el.fold.addEventListener('click', () => {
      if (el.fold.getAttribute('aria-expanded') === 'true') el.root.scrollIntoView({ block: 'nearest' });
    });
    // Typing in the editor is not for the page's shortcuts or the camera's keys.
    for (const type of ['keydown', 'keyup'] as const) el.root.addEventListener(type, (e) => e.stopPropagation());
    this.files = modeFiles();
    this.build();
    this.status('ok');
  }

  /** The ?core=wasm page: the C++ twin draws and links only its own shaders. */
  disable(reason: string): void {
    this.disabled = reason;
    for (const e of this.editors) e.text.readOnly = true;
    this.el.reset.disabled = this.el.load.disabled = true;
    this.el.hint.textContent = reason;
    this.el.hint.hidden = false;
  }

  /** A normal render mode: the mode's shaders again (the lab keeps unlinked edits to them). */
  useMode(): void {
    this.cancelPending();
    if (this.viewer.renderer.stages) this.viewer.setStages(null);
    this.running = null;
    if (this.origin.kind !== 'mode') {
      this.origin = { kind: 'mode' };
      this.linked = true;
      this.files = modeFiles();
      this.build();
      this.clearError();
    }
    this.refresh();
  }

  /** One of the example sets; false (and the error in the panel) when it does not link. */
  useExample(example: StageExample): boolean {
    const files = exampleFiles(example);
    this.cancelPending();
    try {
      this.viewer.setStages(files);
    } catch (e) {
      this.fail(e, `${example.label} did not link`);
      return false;
    }
    this.origin = { kind: 'example', example };
    this.files = files;
    this.running = `stages:${example.id}`;
    this.linked = true;
    this.build();
    this.clearError();
    this.refresh();
    return true;
  }

  /** Files that are already linked (the page's ?shader=URL), shown as a custom set. */
  adopt(files: readonly ShaderFile[], label: string): void {
    this.files = files.map((f) => ({ name: f.name, source: f.source }));
    this.origin = { kind: 'files', label, files: this.files.map((f) => ({ ...f })), fromMode: false };
    this.running = 'stages:custom';
    this.linked = true;
    this.build();
    this.clearError();
    this.refresh();
  }

  /** The user's own stage files, from the file input. */
  async loadFiles(list: readonly File[]): Promise<void> {
    if (!list.length || this.disabled) return;
    let files: ShaderFile[];
    try {
      files = await Promise.all(list.map(async (f) => ({ name: f.name, source: await f.text() })));
    } catch (e) {
      this.fail(e, 'could not read the files');
      return;
    }
    files.sort((a, b) => stageRank(a.name) - stageRank(b.name));
    this.el.fold.setAttribute('aria-expanded', 'true');
    this.cancelPending();
    this.origin = {
      kind: 'files',
      label: files.map((f) => f.name).join(', '),
      files: files.map((f) => ({ ...f })),
      fromMode: false,
    };
    this.files = files;
    this.build();
    this.apply();
  }

  /** Back to the example's files, the files as loaded, or (for edited mode shaders) the mode. */
  reset(): void {
    if (this.disabled) return;
    const o = this.origin;
    if (o.kind === 'example') this.useExample(o.example);
    else if (o.kind === 'files' && !o.fromMode) {
      this.cancelPending();
      this.files = o.files.map((f) => ({ ...f }));
      this.build();
      this.apply();
    } else {
      this.origin = { kind: 'files', label: '', files: [], fromMode: true }; // so useMode rebuilds
      this.useMode();
    }
    this.changed();
  }

  /** After each frame drawn without error. */
  drew(): void {
    this.lastDrawn = this.viewer.renderer.stages;
    this.lastDrawnRunning = this.running;
  }

  /**
   * A frame failed while user stages were in use (a program for the scene's lights or maps
   * did not link): the error goes to the panel and the last stages that drew come back,
   * or the mode's shaders. Returns false when no stages were in use (a bug, not the user's).
   */
  frameFailed(e: unknown): boolean {
    const current = this.viewer.renderer.stages;
    if (!current) return false;
    const back = this.lastDrawn && this.lastDrawn !== current ? this.lastDrawn : null;
    try {
      this.viewer.setStages(back);
    } catch {
      this.viewer.setStages(null);
    }
    this.running = this.viewer.renderer.stages ? this.lastDrawnRunning : null;
    this.linked = false;
    this.fail(e, 'the files linked but failed while drawing the scene');
    this.refresh();
    this.changed();
    return true;
  }

  /** Shows a message that is not a shader error (e.g. a bad ?stages= value). */
  message(text: string): void {
    this.showError(text, null);
  }

  // ---- editing ----------------------------------------------------------------------

  private edited(i: number): void {
    const ed = this.editors[i]!;
    this.files[i] = { name: this.files[i]!.name, source: ed.text.value };
    this.numberLines(ed);
    this.cancelPending();
    this.linked = false;
    this.status('pending');
    this.timer = setTimeout(() => {
      this.timer = undefined;
      this.apply();
    }, LAB_DELAY_MS);
  }

  private cancelPending(): void {
    if (this.timer !== undefined) clearTimeout(this.timer);
    this.timer = undefined;
  }

  /** Links the editor's files; on an error the previous program stays on screen. */
  private apply(): void {
    try {
      this.viewer.setStages(this.files.map((f) => ({ name: f.name, source: f.source })));
    } catch (e) {
      this.linked = false;
      this.fail(e, 'the previous shaders stay on screen');
      this.refresh();
      return;
    }
    this.linked = true;
    if (this.origin.kind === 'mode') this.origin = { kind: 'files', label: '', files: modeFiles(), fromMode: true };
    if (this.origin.kind !== 'example') this.running = 'stages:custom';
    else this.running = `stages:${this.origin.example.id}`;
    this.clearError();
    this.refresh();
    this.changed();
  }

  // ---- the panel --------------------------------------------------------------------

  private build(): void {
    this.el.tabs.replaceChildren();
    this.el.editors.replaceChildren();
    this.editors = this.files.map((f, i) => {
      const tab = document.createElement('button');
      tab.type = 'button';
      tab.className = 'tab';
      tab.setAttribute('role', 'tab');
      tab.dataset.file = f.name;
      const name = document.createElement('span');
      name.textContent = f.name;
      const stage = document.createElement('span');
      stage.className = 'stage';
      stage.textContent = stageOf(f.name);
      tab.append(name, stage);
      tab.addEventListener('click', () => this.show(i));

      const pane = document.createElement('div');
      pane.className = 'editor';
      pane.setAttribute('role', 'tabpanel');
      pane.dataset.file = f.name;
      const gutter = document.createElement('div');
      gutter.className = 'gutter';
      gutter.setAttribute('aria-hidden', 'true');
      const band = document.createElement('div');
      band.className = 'band';
      band.hidden = true;
      const text = document.createElement('textarea');
      text.value = f.source;
      text.spellcheck = false;
      text.wrap = 'off';
      text.setAttribute('autocapitalize', 'off');
      text.setAttribute('autocomplete', 'off');
      text.setAttribute('aria-label', `${f.name} (${stageOf(f.name)} shader)`);
      text.readOnly = this.disabled !== null;
      text.addEventListener('input', () => this.edited(i));
      text.addEventListener('scroll', () => this.syncScroll(ed));
      text.addEventListener('keydown', (e) => {
        // Tab indents rather than leaving the editor.
        if (e.key !== 'Tab' || e.shiftKey || e.ctrlKey || e.altKey || e.metaKey) return;
        e.preventDefault();
        document.execCommand('insertText', false, '  ');
      });
      pane.append(gutter, band, text);
      const ed: Editor = { tab, pane, text, gutter, band, lines: 0 };
      this.numberLines(ed);
      return ed;
    });
    for (const e of this.editors) {
      this.el.tabs.append(e.tab);
      this.el.editors.append(e.pane);
    }
    this.show(0);
    this.refresh();
  }

  private show(i: number): void {
    this.active = Math.min(i, this.editors.length - 1);
    this.editors.forEach((e, j) => {
      e.tab.setAttribute('aria-selected', String(j === this.active));
      e.pane.hidden = j !== this.active;
    });
  }

  private numberLines(ed: Editor): void {
    const n = ed.text.value.split('\n').length;
    if (n === ed.lines) return;
    const marked = ed.gutter.querySelector('.error-line')?.textContent;
    ed.gutter.replaceChildren(
      ...Array.from({ length: n }, (_, k) => {
        const d = document.createElement('div');
        d.textContent = String(k + 1);
        if (String(k + 1) === marked) d.className = 'error-line';
        return d;
      }),
    );
    ed.lines = n;
  }

  private syncScroll(ed: Editor): void {
    ed.gutter.scrollTop = ed.text.scrollTop;
    const line = Number(ed.band.dataset.line ?? 0);
    if (line) ed.band.style.top = `${PAD_PX + (line - 1) * LINE_PX - ed.text.scrollTop}px`;
  }

  /** What the lab shows and where it came from, and how the program runs. */
  private refresh(): void {
    const o = this.origin;
    let what: string;
    if (o.kind === 'mode') what = `The ${this.modeLabel()} mode's shaders`;
    else if (o.kind === 'example') what = `Example: ${o.example.label}`;
    else if (o.fromMode) what = 'Custom stages, from the mode shaders';
    else what = `Custom stages: ${o.label}`;
    this.el.origin.textContent = this.linked ? what : `${what} — not linked; the previous shaders draw`;
    if (!this.disabled) {
      this.el.hint.hidden = o.kind !== 'mode' || this.viewer.renderer.stages !== null;
      this.el.hint.textContent =
        'Read-only: these are the render mode’s own mesh.vert and mesh.frag. Editing them, or loading files, switches to custom stages made from them.';
    }
    this.el.emulation.replaceChildren();
    const head = document.createElement('strong');
    let info: { emulated: boolean; emulation?: string } | null = null;
    try {
      // Linked already by setStages, so this costs nothing; the mode shaders are not asked for.
      if (this.viewer.renderer.stages) info = this.viewer.renderer.program().info;
    } catch {
      info = null;
    }
    if (!this.viewer.renderer.stages) {
      head.textContent = 'Mode shaders';
      this.el.emulation.append(head, ' (mesh.vert and mesh.frag), all stages in hardware.');
    } else if (info?.emulated && info.emulation) {
      head.textContent = 'Emulated on WebGL2';
      const list = document.createElement('ul');
      for (const pass of info.emulation.split('; ')) {
        const li = document.createElement('li');
        li.textContent = pass;
        list.append(li);
      }
      this.el.emulation.append(head, list);
    } else {
      head.textContent = 'All stages in hardware';
      this.el.emulation.append(head, '.');
    }
  }

  private status(s: 'ok' | 'pending' | 'error'): void {
    this.el.root.dataset.status = s;
  }

  private clearError(): void {
    this.el.error.hidden = true;
    this.el.error.replaceChildren();
    for (const e of this.editors) this.mark(e, 0);
    this.status('ok');
  }

  private fail(e: unknown, consequence: string): void {
    const message = e instanceof ValoError ? e.message : `Unexpected error: ${String(e)}`;
    const shaderError = e instanceof ShaderError ? e : null;
    this.showError(`${message}\n(${consequence}.)`, shaderError);
    if (!(e instanceof ValoError)) console.error(e);
  }

  /** The error under the editor, its file's tab shown and its line marked. */
  private showError(text: string, e: ShaderError | null): void {
    this.el.fold.setAttribute('aria-expanded', 'true');
    this.el.error.textContent = text;
    delete this.el.error.dataset.file;
    delete this.el.error.dataset.line;
    this.el.error.hidden = false;
    this.el.error.scrollIntoView({ block: 'nearest' });
    this.status('error');
    for (const ed of this.editors) this.mark(ed, 0);
    const i = e ? this.files.findIndex((f) => f.name === e.file) : -1;
    if (i < 0) return;
    this.el.error.dataset.file = e!.file;
    this.el.error.dataset.line = String(e!.line);
    this.show(i);
    this.mark(this.editors[i]!, e!.line);
  }

  private mark(ed: Editor, line: number): void {
    ed.tab.classList.toggle('has-error', line > 0);
    ed.gutter.querySelector('.error-line')?.classList.remove('error-line');
    ed.band.hidden = line <= 0;
    ed.band.dataset.line = String(Math.max(line, 0));
    if (line <= 0) return;
    ed.gutter.children[line - 1]?.classList.add('error-line');
    // Into view, unless it is already: the editor is where the user types.
    const top = (line - 1) * LINE_PX;
    const t = ed.text;
    if (t.clientHeight && (top < t.scrollTop || top + LINE_PX > t.scrollTop + t.clientHeight - LINE_PX)) {
      t.scrollTop = Math.max(0, top - t.clientHeight / 3);
    }
    this.syncScroll(ed);
  }
}

/** Tabs in pipeline order, whatever order the files were picked in. */
function stageRank(name: string): number {
  const order = ['vertex', 'tess-control', 'tess-evaluation', 'geometry', 'fragment'];
  const i = order.indexOf(stageOf(name));
  return i < 0 ? order.length : i;
}
