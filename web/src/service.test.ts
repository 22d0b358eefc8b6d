import { describe, expect, it } from 'vitest';
import { isReply, type Rgba } from './protocol';
import { answer, wasmEngine, type Engine } from './service';

const fake: Engine = {
  examplePairs: () => [{ name: 'circle', description: 'round' }],
  exampleCanvasSide: () => 400,
  drawExamplePair: (name, width, height) => {
    if (name !== 'circle')
      throw new Error(`there is no example pair named "${name}" (choose one of: circle)`);
    return new Uint8ClampedArray(width * height * 4).fill(255);
  },
};

describe('answer', () => {
  it('answers each request with a valid reply of the same id and kind', () => {
    const list = answer({ id: 4, kind: 'examples' }, fake);
    expect(list).toEqual({
      id: 4,
      kind: 'examples',
      examples: [{ name: 'circle', description: 'round' }],
      side: 400,
    });
    const drawn = answer(
      { id: 5, kind: 'drawExample', name: 'circle', width: 3, height: 2, colors: [] },
      fake,
    );
    expect(drawn).toMatchObject({ id: 5, kind: 'drawExample', picture: { width: 3, height: 2 } });
    expect(isReply(list) && isReply(drawn)).toBe(true);
  });

  it('turns what the core throws into an error reply carrying its message', () => {
    const reply = answer(
      { id: 6, kind: 'drawExample', name: 'square', width: 3, height: 2, colors: [] },
      fake,
    );
    expect(reply).toEqual({
      id: 6,
      kind: 'error',
      message: 'there is no example pair named "square" (choose one of: circle)',
    });
  });

  it('answers a malformed request that has an id, and throws for one without', () => {
    expect(answer({ id: 8, kind: 'drawExample', name: 'circle' }, fake)).toMatchObject({
      id: 8,
      kind: 'error',
    });
    expect(() => answer('hello', fake)).toThrow(/without a request id/);
  });
});

describe('wasmEngine', () => {
  it('copies and frees the wasm objects, and packs colours as bytes', () => {
    const freed: string[] = [];
    let packed: Uint8Array | undefined;
    const engine = wasmEngine({
      examplePairs: () => [{ name: 'n', description: 'd', free: () => freed.push('n') }],
      exampleCanvasSide: () => 400,
      drawExamplePair: (_name, _w, _h, colors) => {
        packed = colors;
        return new Uint8ClampedArray(4);
      },
    });
    expect(engine.examplePairs()).toEqual([{ name: 'n', description: 'd' }]);
    expect(freed).toEqual(['n']);
    const colors: Rgba[] = [
      [1, 2, 3, 4],
      [5, 6, 7, 8],
    ];
    engine.drawExamplePair('n', 1, 1, colors);
    expect([...(packed ?? [])]).toEqual([1, 2, 3, 4, 5, 6, 7, 8]);
  });
});
