import { describe, expect, it } from 'vitest';
import { isPicture, isReply, isRequest, isRgba, transferables, type Reply } from './protocol';

const picture = (width: number, height: number, length = width * height * 4) => ({
  width,
  height,
  rgba: new Uint8ClampedArray(length),
});

describe('isRequest', () => {
  it('accepts every kind of well-formed request', () => {
    expect(isRequest({ id: 0, kind: 'examples' })).toBe(true);
    expect(
      isRequest({
        id: 7,
        kind: 'drawExample',
        name: 'x',
        width: 4,
        height: 3,
        colors: [[1, 2, 3, 255]],
      }),
    ).toBe(true);
  });

  it('refuses unknown kinds, bad ids and bad arguments', () => {
    expect(isRequest({ id: 0, kind: 'nope' })).toBe(false);
    expect(isRequest({ kind: 'examples' })).toBe(false);
    expect(isRequest({ id: -1, kind: 'examples' })).toBe(false);
    expect(isRequest({ id: 0.5, kind: 'examples' })).toBe(false);
    expect(isRequest(null)).toBe(false);
    const draw = { id: 1, kind: 'drawExample', name: 'x', width: 4, height: 3, colors: [] };
    expect(isRequest(draw)).toBe(true);
    expect(isRequest({ ...draw, width: 0 })).toBe(false);
    expect(isRequest({ ...draw, height: 2.5 })).toBe(false);
    expect(isRequest({ ...draw, name: 3 })).toBe(false);
    expect(isRequest({ ...draw, colors: [[0, 0, 0]] })).toBe(false);
    expect(isRequest({ ...draw, colors: [[0, 0, 0, 256]] })).toBe(false);
    const gif = {
      id: 2,
      kind: 'export',
      what: 'warp-gif',
      step: 0,
      style: {},
      width: 4,
      height: 3,
    };
    expect(isRequest(gif)).toBe(true);
    expect(isRequest({ ...gif, what: 'mp4' })).toBe(false);
    const chart = { id: 3, kind: 'chart', yTicks: 5, xTicks: 8 };
    expect(isRequest(chart)).toBe(true);
    expect(isRequest({ ...chart, yTicks: 1 })).toBe(false);
    expect(isRequest({ ...chart, xTicks: 4.5 })).toBe(false);
  });
});

describe('isRgba', () => {
  it('wants four bytes', () => {
    expect(isRgba([0, 128, 255, 255])).toBe(true);
    expect(isRgba([0, 128, 255])).toBe(false);
    expect(isRgba([0, 128, -1, 255])).toBe(false);
    expect(isRgba([0, 128, 1.5, 255])).toBe(false);
    expect(isRgba('red')).toBe(false);
  });
});

describe('isPicture', () => {
  it('checks the buffer holds exactly width × height pixels', () => {
    expect(isPicture(picture(3, 2))).toBe(true);
    expect(isPicture(picture(3, 2, 23))).toBe(false);
    expect(isPicture({ width: 1, height: 1, rgba: new Uint8Array(4) })).toBe(false);
    expect(isPicture(picture(0, 2))).toBe(false);
  });
});

describe('isReply', () => {
  it('accepts each kind of reply and refuses malformed ones', () => {
    expect(isReply({ id: 1, kind: 'error', message: 'no' })).toBe(true);
    expect(isReply({ id: 1, kind: 'error' })).toBe(false);
    expect(
      isReply({ id: 2, kind: 'examples', examples: [{ name: 'a', description: 'b' }], side: 400 }),
    ).toBe(true);
    expect(isReply({ id: 2, kind: 'examples', examples: [{ name: 'a' }], side: 400 })).toBe(false);
    expect(isReply({ id: 2, kind: 'examples', examples: [], side: 0 })).toBe(false);
    expect(isReply({ id: 3, kind: 'drawExample', picture: picture(2, 2) })).toBe(true);
    expect(isReply({ id: 3, kind: 'drawExample', picture: picture(2, 2, 15) })).toBe(false);
    expect(isReply({ kind: 'error', message: 'no' })).toBe(false);
    expect(isReply({ id: 4, kind: 'progress', step: 3, meanDistance: 2, maxSteps: 9 })).toBe(true);
    expect(isReply({ id: 4, kind: 'progress', step: '3' })).toBe(false);
    // An export's progress has no distance.
    expect(isReply({ id: 4, kind: 'progress', step: 3, meanDistance: null, maxSteps: 9 })).toBe(
      true,
    );
    const gif = { id: 6, kind: 'export', bytes: new Uint8Array(3), mime: 'image/gif' };
    expect(isReply({ ...gif, stopped: false })).toBe(true);
    expect(isReply(gif)).toBe(false);
    expect(isReply({ id: 7, kind: 'stopExport', stopping: true })).toBe(true);
    expect(isReply({ id: 7, kind: 'stopExport' })).toBe(false);
    const legend = { caption: 'z', ticks: [], colors: [] };
    expect(isReply({ id: 5, kind: 'heatmap', picture: picture(2, 2), legend })).toBe(true);
    // The heat map's and the mode view's text comes beside the picture.
    expect(isReply({ id: 5, kind: 'heatmap', picture: picture(2, 2) })).toBe(false);
    const mode = { id: 6, kind: 'modeView', picture: picture(2, 2), count: 4, legend };
    expect(isReply({ ...mode, caption: 'mode 1 of 4' })).toBe(true);
    expect(isReply(mode)).toBe(false);
    expect(isReply({ id: 5, kind: 'contour', shape: null })).toBe(false);
  });
});

describe('transferables', () => {
  it('hands over the pixel buffer of a picture and nothing else', () => {
    const reply: Reply = { id: 0, kind: 'drawExample', picture: picture(2, 2) };
    expect(transferables(reply)).toEqual([
      reply.kind === 'drawExample' && reply.picture.rgba.buffer,
    ]);
    expect(transferables({ id: 0, kind: 'error', message: 'x' })).toEqual([]);
    expect(transferables({ id: 0, kind: 'examples', examples: [], side: 1 })).toEqual([]);
  });

  it('really moves the buffer across a message channel', () => {
    const reply: Reply = { id: 0, kind: 'drawExample', picture: picture(2, 2) };
    const { port1 } = new MessageChannel();
    port1.postMessage(reply, transferables(reply));
    // A transferred buffer is detached from the sender: no copy was made.
    expect(reply.kind === 'drawExample' && reply.picture.rgba.byteLength).toBe(0);
    port1.close();
  });
});
