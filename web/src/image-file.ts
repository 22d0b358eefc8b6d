/**
 * Image files as the page keeps them: PNG. The wasm decodes no image file (its decoders would
 * add 160 kB gzipped to the page, and the browser has better ones, WebP and AVIF too): the
 * worker has the browser decode the PNG into pixels for the core (codec.ts). So any other
 * format is decoded here and re-encoded as PNG, which keeps the image morph, the session and
 * the embed page on one format; a PNG is checked here as the native core checks it (its
 * chunks whole and its size within bounds) before the browser decodes it.
 */

import { canvas2d } from './codec';

/** The largest accepted width and height in pixels, as the core's `DEFAULT_MAX_SIDE`. */
export const MAX_SIDE = 8192;

const PNG_SIGNATURE = [0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a];

/** Whether the bytes start with the PNG signature. */
export function isPng(bytes: Uint8Array): boolean {
  return PNG_SIGNATURE.every((b, i) => bytes[i] === b);
}

/** Whether the bytes start like a JPEG (start-of-image marker FF D8 FF). */
export function isJpeg(bytes: Uint8Array): boolean {
  return bytes[0] === 0xff && bytes[1] === 0xd8 && bytes[2] === 0xff;
}

/**
 * Whether a JPEG's last scan (FF DA) is followed by the end-of-image marker (FF D9), as the core
 * checks it (io/image.rs): browsers show a file cut short with its missing part filled in, and
 * a contour traced on that would follow the cut. Entropy-coded data stuffs every FF byte with
 * 00, so both pairs occur only as markers.
 */
export function jpegIsComplete(bytes: Uint8Array): boolean {
  let lastScan = -1;
  for (let i = bytes.length - 2; i >= 0; i--) {
    if (bytes[i] === 0xff && bytes[i + 1] === 0xda) {
      lastScan = i;
      break;
    }
  }
  if (lastScan < 0) return false;
  for (let i = lastScan + 2; i + 1 < bytes.length; i++) {
    if (bytes[i] === 0xff && bytes[i + 1] === 0xd9) return true;
  }
  return false;
}

/** CRC-32 (ISO 3309, as PNG's chunks carry it) of `bytes`, by the byte-wise table. */
const CRC_TABLE = Uint32Array.from({ length: 256 }, (_, n) => {
  let c = n;
  for (let k = 0; k < 8; k++) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
  return c >>> 0;
});

function crc32(bytes: Uint8Array): number {
  let c = 0xffffffff;
  for (const b of bytes) c = (CRC_TABLE[(c ^ b) & 0xff] ?? 0) ^ (c >>> 8);
  return (c ^ 0xffffffff) >>> 0;
}

/** The width and height of a PNG (its IHDR chunk's first fields), or null for too short a file. */
export function pngSize(bytes: Uint8Array): { width: number; height: number } | null {
  if (bytes.length < 24) return null;
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.length);
  return { width: view.getUint32(16), height: view.getUint32(20) };
}

/**
 * What is damaged in a PNG's chunks, or null: each chunk (length, type, data, CRC) must be
 * whole and carry its checksum, from IHDR first to IEND. Browsers show a PNG cut short with
 * its missing rows blank, and a contour traced on that would follow the cut.
 */
export function pngDefect(bytes: Uint8Array): string | null {
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.length);
  const name = (at: number) => String.fromCharCode(...bytes.subarray(at, at + 4));
  for (let at = PNG_SIGNATURE.length, first = true; ; first = false) {
    if (at + 12 > bytes.length) return 'the data stops before the end of the image (IEND)';
    const length = view.getUint32(at);
    const type = name(at + 4);
    if (first && type !== 'IHDR') return 'the header (IHDR) is missing';
    if (at + 12 + length > bytes.length) return `the ${type} chunk is cut short`;
    if (crc32(bytes.subarray(at + 4, at + 8 + length)) !== view.getUint32(at + 8 + length))
      return `the ${type} chunk's checksum does not match its data`;
    if (type === 'IEND') return null;
    at += 12 + length;
  }
}

/** The refusal of an image `width` × `height` pixels, or null when it is within bounds. */
function tooLarge(width: number, height: number): string | null {
  return width > MAX_SIDE || height > MAX_SIDE
    ? `the image is ${width}×${height} pixels, more than the ${MAX_SIDE}×${MAX_SIDE} allowed (scale it down)`
    : null;
}

/**
 * What is wrong with the file before any decoding, or null: an empty file, a JPEG cut short,
 * or a PNG damaged, cut short or too large. `name` is the file's name, for the message.
 */
export function refusal(bytes: Uint8Array, name: string): string | null {
  if (bytes.length === 0) return `${name} is empty (open an image or a physmorph-shape/1 file)`;
  if (isJpeg(bytes) && !jpegIsComplete(bytes))
    return `the JPEG image ${name} is damaged or truncated: the data stops before the end-of-image marker (re-export or re-download it)`;
  if (isPng(bytes)) {
    const defect = pngDefect(bytes);
    if (defect)
      return `the PNG image ${name} is damaged or truncated: ${defect} (re-export or re-download it)`;
    const size = pngSize(bytes);
    return size && tooLarge(size.width, size.height);
  }
  return null;
}

/** An image file ready for the core: PNG bytes, and the picture the browser decoded. */
export interface ReadImage {
  readonly png: Uint8Array<ArrayBuffer>;
  /** The decoded picture, to show (the caller owns it). */
  readonly bitmap: ImageBitmap;
}

/**
 * Reads an image file's bytes for the core: checked ({@link refusal}), decoded by the browser,
 * checked against {@link MAX_SIDE}, and re-encoded as PNG unless it is one. Rejects with a
 * "what (what to do)" message when the browser cannot decode it.
 */
export async function readImage(bytes: Uint8Array<ArrayBuffer>, name: string): Promise<ReadImage> {
  const refused = refusal(bytes, name);
  if (refused) throw new Error(refused);
  let bitmap: ImageBitmap;
  try {
    bitmap = await createImageBitmap(new Blob([bytes]));
  } catch {
    throw new Error(
      isPng(bytes)
        ? `the PNG image ${name} could not be decoded (re-export or re-download it)`
        : `${name} is not an image this browser can read (open a PNG, JPEG, GIF, BMP or WebP file)`,
    );
  }
  const { width, height } = bitmap;
  const large = tooLarge(width, height);
  if (large) {
    bitmap.close();
    throw new Error(large);
  }
  if (isPng(bytes)) return { png: bytes, bitmap };
  let context: OffscreenCanvasRenderingContext2D;
  try {
    context = canvas2d(width, height);
  } catch (thrown) {
    bitmap.close();
    throw thrown;
  }
  context.drawImage(bitmap, 0, 0);
  const blob = await context.canvas.convertToBlob({ type: 'image/png' });
  return { png: new Uint8Array(await blob.arrayBuffer()), bitmap };
}
