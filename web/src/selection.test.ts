import { describe, expect, it } from 'vitest';
import { exampleFromHash, hashFor } from './selection';

const names = ['circle-to-ellipse', 'square-to-flower'];

describe('selection', () => {
  it('picks the example named in the fragment', () => {
    expect(exampleFromHash('#example=square-to-flower', names)).toBe('square-to-flower');
  });

  it('falls back to the first example when none or an unknown one is named', () => {
    expect(exampleFromHash('', names)).toBe('circle-to-ellipse');
    expect(exampleFromHash('#example=nope', names)).toBe('circle-to-ellipse');
    expect(exampleFromHash('#example=x', [])).toBeUndefined();
  });

  it('round-trips any name through the fragment', () => {
    for (const name of [...names, 'a b&c=d#e']) {
      expect(exampleFromHash(hashFor(name), [name, 'other'].reverse())).toBe(name);
    }
  });
});
