import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { isJpeg, isPng, jpegIsComplete, refusal } from './image-file';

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
});
