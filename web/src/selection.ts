/**
 * Which example the page shows, kept in the URL fragment (`#example=NAME`) so that a link or an
 * embedding page can pick one.
 */

/** The example named in `hash` when it exists, else the first (default) one. */
export function exampleFromHash(hash: string, names: readonly string[]): string | undefined {
  const asked = new URLSearchParams(hash.replace(/^#/, '')).get('example');
  return asked !== null && names.includes(asked) ? asked : names[0];
}

/** The fragment that selects `name`. */
export function hashFor(name: string): string {
  return `#${new URLSearchParams({ example: name }).toString()}`;
}
