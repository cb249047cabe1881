import type { Node } from 'valo';
import type { Diagnostic, DiagnosticLevel } from 'valo/fbx';

/** Every name from a file goes into the page as text, never as HTML. */
function el<K extends keyof HTMLElementTagNameMap>(
  tag: K,
  className?: string,
  text?: string,
): HTMLElementTagNameMap[K] {
  const e = document.createElement(tag);
  if (className) e.className = className;
  if (text !== undefined) e.textContent = text;
  return e;
}

const MAX_TREE_NODES = 3000;

export interface TreeHandlers {
  select(node: Node): void;
  toggle(node: Node, visible: boolean): void;
  /** Nodes a clip animates, marked in the tree. */
  animated?: ReadonlySet<Node>;
}

/** The scene tree: nodes with their meshes, lights, cameras and materials. */
export function renderTree(list: HTMLElement, root: Node, h: TreeHandlers): void {
  list.replaceChildren();
  let count = 0;
  const rows = new Map<Node, HTMLElement>();
  const add = (node: Node, parent: HTMLElement): void => {
    if (count++ > MAX_TREE_NODES) return;
    const li = el('li');
    const row = el('div', 'row');
    const vis = el('input', 'vis');
    vis.type = 'checkbox';
    vis.checked = node.visible;
    vis.title = 'Show or hide';
    vis.addEventListener('click', (e) => e.stopPropagation());
    vis.addEventListener('change', () => h.toggle(node, vis.checked));
    row.append(vis, el('span', 'name', node.name || '(unnamed)'));
    const kinds = [node.mesh && 'mesh', node.light && `${node.light.kind} light`, node.camera && 'camera'].filter(
      Boolean,
    ) as string[];
    if (kinds.length) row.append(el('span', 'kind', kinds.join(', ')));
    row.addEventListener('click', () => {
      for (const r of rows.values()) r.classList.remove('selected');
      row.classList.add('selected');
      h.select(node);
    });
    if (h.animated?.has(node)) {
      row.classList.add('animated');
      row.title = 'animated by a clip';
    }
    rows.set(node, row);
    li.append(row);
    if (node.mesh) {
      for (const m of node.mesh.materials)
        li.append(el('div', 'mat', `◆ ${m.name}${m.maps.diffuse ? ` (${m.maps.diffuse.name})` : ''}`));
    }
    if (node.children.length) {
      const ul = el('ul');
      for (const c of node.children) add(c, ul);
      li.append(ul);
    }
    parent.append(li);
  };
  add(root, list);
  if (count > MAX_TREE_NODES) list.append(el('li', 'kind', `… ${count - MAX_TREE_NODES} more nodes not listed`));
}

export function renderDiagnostics(
  list: HTMLElement,
  entries: readonly Diagnostic[],
  levels: ReadonlySet<DiagnosticLevel>,
): void {
  list.replaceChildren();
  const shown = entries.filter((d) => levels.has(d.level));
  for (const d of shown.slice(0, 500)) {
    const li = el('li', d.level);
    li.append(el('span', 'level', d.level), el('span', 'code', d.code));
    li.append(document.createTextNode(`${d.subject ? `${d.subject}: ` : ''}${d.message}`));
    li.title = d.file;
    list.append(li);
  }
  if (!shown.length)
    list.append(el('li', 'info', entries.length ? 'Nothing at the chosen levels.' : 'Nothing to report.'));
  if (shown.length > 500) list.append(el('li', 'info', `… and ${shown.length - 500} more`));
}

/** Collapsible panels: each .fold button toggles its section. */
export function wireFolds(root: ParentNode): void {
  for (const b of root.querySelectorAll<HTMLButtonElement>('.fold')) {
    b.addEventListener('click', () =>
      b.setAttribute('aria-expanded', String(b.getAttribute('aria-expanded') !== 'true')),
    );
  }
}
