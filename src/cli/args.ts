/** A usage error: one line for the user, exit code 2. */
export class UsageError extends Error {
  constructor(message: string) {
    super(message);
    this.name = 'UsageError';
  }
}

export interface Parsed {
  positional: string[];
  flags: Map<string, string | true>;
}

/** `--name value`, `--name=value`, `-o value` and bare `--flag`; only the names in `spec` are allowed. */
export function parseArgs(
  argv: readonly string[],
  spec: Record<string, 'value' | 'flag'>,
  aliases: Record<string, string> = {},
): Parsed {
  const positional: string[] = [];
  const flags = new Map<string, string | true>();
  for (let i = 0; i < argv.length; i++) {
    const a = argv[i]!;
    if (!a.startsWith('-') || a === '-') {
      positional.push(a);
      continue;
    }
    let [name, value] = a.includes('=') ? [a.slice(0, a.indexOf('=')), a.slice(a.indexOf('=') + 1)] : [a, undefined];
    name = aliases[name] ?? name;
    const kind = spec[name];
    if (!kind) throw new UsageError(`unknown option ${name}`);
    if (kind === 'flag') {
      if (value !== undefined) throw new UsageError(`${name} takes no value`);
      flags.set(name, true);
    } else {
      value ??= argv[++i];
      if (value === undefined || value.startsWith('--')) throw new UsageError(`${name} needs a value`);
      flags.set(name, value);
    }
  }
  return { positional, flags };
}
