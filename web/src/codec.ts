/**
 * Image files to the core's pixels and back, by the browser's codecs. The wasm decodes and
 * encodes no image file: the png crate alone is 74 kB of the gzipped module, and the browser
 * has codecs for every format it shows. The worker decodes the PNG bytes the page keeps
 * (web/src/image-file.ts makes every file PNG) into straight RGBA for the core, and encodes the
 * PNG exports from the core's pixels.
 */

import type { Picture } from './protocol';

/** The browser's image codecs as the worker uses them; tests give a fake. */
export interface Codec {
  /** The straight RGBA pixels of an image file; rejects with a "what (what to do)" message
   * naming `name`. */
  decode(bytes: Uint8Array<ArrayBuffer>, name: string): Promise<Picture>;
  /** The PNG file of a picture's pixels. */
  png(picture: Picture): Promise<Uint8Array<ArrayBuffer>>;
}

/**
 * A 2D context of an offscreen canvas of the size, or a message saying what to do: the page's
 * and the worker's one way to draw pixels for the browser's codecs. `readBack`: its pixels
 * will be read, so the canvas is kept in memory rather than on the GPU.
 */
export function canvas2d(
  width: number,
  height: number,
  readBack = false,
): OffscreenCanvasRenderingContext2D {
  const canvas = new OffscreenCanvas(width, height);
  const ctx = canvas.getContext('2d', { willReadFrequently: readBack });
  if (!ctx) throw new Error('this browser gives no 2D canvas for images (try another browser)');
  return ctx;
}

/**
 * The codec of this browser (a worker's or the page's): `createImageBitmap` without colour
 * conversion, so that the core reads the file's own values as the native CLI does (the `image`
 * crate applies no colour profile either), drawn on an offscreen canvas to read its pixels;
 * `convertToBlob` encodes. A canvas keeps premultiplied colour, so a translucent pixel's colour
 * may come back a level or so off; opaque pixels come back exactly.
 */
export const browserCodec: Codec = {
  async decode(bytes, name) {
    let bitmap: ImageBitmap;
    try {
      bitmap = await createImageBitmap(new Blob([bytes]), {
        colorSpaceConversion: 'none',
        premultiplyAlpha: 'none',
      });
    } catch {
      throw new Error(`${name} could not be decoded (re-export or re-download it)`);
    }
    try {
      const { width, height } = bitmap;
      const ctx = canvas2d(width, height, true);
      ctx.drawImage(bitmap, 0, 0);
      const rgba = ctx.getImageData(0, 0, width, height).data;
      return { width, height, rgba };
    } finally {
      bitmap.close();
    }
  },
  async png({ width, height, rgba }) {
    const ctx = canvas2d(width, height);
    ctx.putImageData(new ImageData(rgba, width, height), 0, 0);
    const blob = await ctx.canvas.convertToBlob({ type: 'image/png' });
    return new Uint8Array(await blob.arrayBuffer());
  },
};
