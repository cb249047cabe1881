/** Files from a drop: plain files, whole folders (read recursively) and zips alike. */
export async function droppedFiles(dt: DataTransfer): Promise<File[]> {
  const entries = [...dt.items].map((i) => i.webkitGetAsEntry?.()).filter((e): e is FileSystemEntry => !!e);
  if (!entries.length) return [...dt.files];
  const out: File[] = [];
  const walk = async (entry: FileSystemEntry, path: string): Promise<void> => {
    if (entry.isFile) {
      const file = await new Promise<File>((res, rej) => (entry as FileSystemFileEntry).file(res, rej));
      // Keep the folder path in the name, so textures/wood.png stays findable by base name.
      out.push(path ? new File([file], `${path}/${file.name}`, { type: file.type }) : file);
    } else if (entry.isDirectory) {
      const reader = (entry as FileSystemDirectoryEntry).createReader();
      for (;;) {
        const batch = await new Promise<FileSystemEntry[]>((res, rej) => reader.readEntries(res, rej));
        if (!batch.length) break;
        for (const e of batch) await walk(e, path ? `${path}/${entry.name}` : entry.name);
      }
    }
  };
  for (const e of entries) await walk(e, '');
  return out;
}

/** A URL on this page's own origin, or null: valo never fetches models from elsewhere. */
export function sameOrigin(url: string): URL | null {
  try {
    const u = new URL(url, location.href);
    return u.origin === location.origin ? u : null;
  } catch {
    return null;
  }
}
