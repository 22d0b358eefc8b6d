/**
 * Image files as the core takes them. The wasm decodes PNG only: its JPEG, GIF and BMP decoders
 * would add 90 kB gzipped to the page, and the browser has better ones (WebP and AVIF too). So
 * any other format is decoded here and handed to the core re-encoded as PNG, which also keeps
 * the image morph, the session and the embed page on one format.
 */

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

/**
 * What is wrong with the file before any decoding, or null: an empty file, or a JPEG cut short.
 * `name` is the file's name, for the message.
 */
export function refusal(bytes: Uint8Array, name: string): string | null {
  if (bytes.length === 0) return `${name} is empty (open an image or a physmorph-shape/1 file)`;
  if (isJpeg(bytes) && !jpegIsComplete(bytes))
    return `the JPEG image ${name} is damaged or truncated: the data stops before the end-of-image marker (re-export or re-download it)`;
  return null;
}

/** An image file ready for the core: PNG bytes, and the picture the browser decoded, if it did. */
export interface ReadImage {
  readonly png: Uint8Array<ArrayBuffer>;
  /** The decoded picture of a file that was not PNG (the caller owns it); null for a PNG. */
  readonly bitmap: ImageBitmap | null;
}

/**
 * Reads an image file's bytes for the core: a PNG as it is (the core decodes it and reports its
 * defects), anything else decoded by the browser, checked against {@link MAX_SIDE} and
 * re-encoded as PNG. Rejects with a "what (what to do)" message when the browser cannot decode it.
 */
export async function readImage(bytes: Uint8Array<ArrayBuffer>, name: string): Promise<ReadImage> {
  const refused = refusal(bytes, name);
  if (refused) throw new Error(refused);
  if (isPng(bytes)) return { png: bytes, bitmap: null };
  let bitmap: ImageBitmap;
  try {
    bitmap = await createImageBitmap(new Blob([bytes]));
  } catch {
    throw new Error(
      `${name} is not an image this browser can read (open a PNG, JPEG, GIF, BMP or WebP file)`,
    );
  }
  const { width, height } = bitmap;
  if (width > MAX_SIDE || height > MAX_SIDE) {
    bitmap.close();
    throw new Error(
      `the image is ${width}×${height} pixels, more than the ${MAX_SIDE}×${MAX_SIDE} allowed (scale it down)`,
    );
  }
  const canvas = new OffscreenCanvas(width, height);
  const context = canvas.getContext('2d');
  if (!context) {
    bitmap.close();
    throw new Error('this browser gives no 2D canvas to decode images (try another browser)');
  }
  context.drawImage(bitmap, 0, 0);
  const blob = await canvas.convertToBlob({ type: 'image/png' });
  return { png: new Uint8Array(await blob.arrayBuffer()), bitmap };
}
