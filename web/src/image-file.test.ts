import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { isJpeg, isPng, jpegIsComplete, pngDefect, pngSize, refusal } from './image-file';

const FIXTURES = new URL('../../tests/fixtures/', import.meta.url);
const jpeg = new Uint8Array(readFileSync(new URL('dark_blob_noisy.jpg', FIXTURES)));
const png = new Uint8Array(readFileSync(new URL('star.png', FIXTURES)));

describe('image files', () => {
  it('tells PNG and JPEG by their first bytes, not by a name', () => {
    expect([isPng(png), isJpeg(png)]).toEqual([true, false]);
    expect([isPng(jpeg), isJpeg(jpeg)]).toEqual([false, true]);
    expect(isPng(png.subarray(0, 7))).toBe(false);
  });

  it('finds the end of a whole JPEG, and misses it in one cut short', () => {
    expect(jpegIsComplete(jpeg)).toBe(true);
    for (const cut of [jpeg.length - 2, Math.floor(jpeg.length / 2), 200]) {
      expect(jpegIsComplete(jpeg.subarray(0, cut)), `cut at ${cut}`).toBe(false);
    }
  });

  it('refuses an empty file and a truncated JPEG before decoding, with advice', () => {
    expect(refusal(new Uint8Array(0), 'a.png')).toMatch(/^a\.png is empty \(.+\)$/);
    expect(refusal(jpeg.subarray(0, jpeg.length - 10), 'b.jpg')).toMatch(
      /^the JPEG image b\.jpg is damaged or truncated: .+ \(re-export or re-download it\)$/,
    );
    expect(refusal(jpeg, 'b.jpg')).toBeNull();
    expect(refusal(png, 'a.png')).toBeNull();
  });

  it('reads a PNG’s size from its header and checks every chunk to the end', () => {
    // star.png is the 160 × 120 fixture that the core's tests trace.
    expect(pngSize(png)).toEqual({ width: 160, height: 120 });
    expect(pngDefect(png)).toBeNull();
    for (const cut of [20, 40, Math.floor(png.length / 2), png.length - 1]) {
      expect(pngDefect(png.subarray(0, cut)), `cut at ${cut}`).toMatch(/cut short|stops before/);
    }
    // One byte flipped inside the image data: the chunk's checksum gives it away.
    const flipped = png.slice();
    flipped[png.length - 30] = (flipped[png.length - 30] ?? 0) ^ 0x40;
    expect(pngDefect(flipped)).toMatch(/checksum does not match/);
    const headless = png.slice();
    headless.set([0x49, 0x48, 0x44, 0x45], 12);
    expect(pngDefect(headless)).toBe('the header (IHDR) is missing');
  });

  it('refuses a damaged PNG, and one larger than the core takes, before decoding', () => {
    expect(refusal(png.subarray(0, 60), 'c.png')).toMatch(
      /^the PNG image c\.png is damaged or truncated: .+ \(re-export or re-download it\)$/,
    );
    // The header claims 100000 × 120 pixels; its CRC is made right, so only the size is wrong.
    const huge = png.slice();
    new DataView(huge.buffer).setUint32(16, 100_000);
    const crc = crc32(huge.subarray(12, 29));
    new DataView(huge.buffer).setUint32(29, crc);
    expect(refusal(huge, 'd.png')).toBe(
      'the image is 100000×120 pixels, more than the 8192×8192 allowed (scale it down)',
    );
  });
});

/** CRC-32 as PNG computes it, bit by bit: independent of the module's table. */
function crc32(bytes: Uint8Array): number {
  let c = 0xffffffff;
  for (const b of bytes) {
    c ^= b;
    for (let k = 0; k < 8; k++) c = c & 1 ? (c >>> 1) ^ 0xedb88320 : c >>> 1;
  }
  return (c ^ 0xffffffff) >>> 0;
}
