/** Small DOM helpers shared by the page's views. */

export function element<T extends Element>(
  selector: string,
  type: abstract new () => T,
  root: ParentNode = document,
): T {
  const found = root.querySelector(selector);
  if (!(found instanceof type)) throw new Error(`the page lacks ${selector}`);
  return found;
}

/** Creates an element with attributes and children. */
export function h<K extends keyof HTMLElementTagNameMap>(
  tag: K,
  attrs: Record<string, string> = {},
  ...children: (Node | string)[]
): HTMLElementTagNameMap[K] {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  e.append(...children);
  return e;
}

/** Shows `message` in an error slot (empty: clears it). */
export function say(slot: HTMLElement, message: string): void {
  slot.textContent = message;
  slot.hidden = message === '';
}

/** Puts a core picture on a canvas, resizing it to the picture. */
export function paint(
  canvas: HTMLCanvasElement,
  picture: { width: number; height: number; rgba: Uint8ClampedArray<ArrayBuffer> },
): void {
  const context = canvas.getContext('2d');
  if (!context) throw new Error('this browser cannot draw on a canvas');
  if (canvas.width !== picture.width) canvas.width = picture.width;
  if (canvas.height !== picture.height) canvas.height = picture.height;
  context.putImageData(new ImageData(picture.rgba, picture.width, picture.height), 0, 0);
}

/** Offers `bytes` as a download named `name`. */
export function download(bytes: BlobPart, name: string, mime: string): void {
  const url = URL.createObjectURL(new Blob([bytes], { type: mime }));
  const a = h('a', { href: url, download: name });
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10_000);
}

/**
 * The bytes of a base64 `data:` URL, decoded here: fetching it would be a request that the
 * page's policy (connect-src 'self') refuses.
 */
export function bytesOfDataUrl(url: string): Uint8Array<ArrayBuffer> {
  const comma = url.indexOf(',');
  if (!url.startsWith('data:') || !url.slice(0, comma).endsWith(';base64')) {
    throw new Error('the stored image is not a base64 data URL (open the image again)');
  }
  const text = atob(url.slice(comma + 1));
  const bytes = new Uint8Array(text.length);
  for (let i = 0; i < text.length; i++) bytes[i] = text.charCodeAt(i);
  return bytes;
}

/** A canvas whose bitmap follows its CSS box (see [`fitCanvas`]). */
export interface Fitted {
  /** The bitmap size the canvas should be drawn at now, device pixels. */
  size(): { width: number; height: number };
}

/** Largest side of a fitted canvas's bitmap, device pixels: a huge window or zoom does not ask
 * the core for a frame of tens of megapixels. */
const MOST_PIXELS = 2400;

/**
 * Keeps `canvas`'s bitmap at its CSS box times the device pixel ratio, so that what the core
 * draws is shown pixel for pixel (sharp on a high-density screen), and calls `resized` after a
 * change. A hidden canvas (an unselected tab) keeps its size until it is shown.
 */
export function fitCanvas(canvas: HTMLCanvasElement, resized: () => void): Fitted {
  let size = { width: canvas.width, height: canvas.height };
  const fit = () => {
    const box = canvas.getBoundingClientRect();
    if (box.width === 0 || box.height === 0) return;
    const ratio = window.devicePixelRatio || 1;
    const side = (css: number) => Math.max(1, Math.min(MOST_PIXELS, Math.round(css * ratio)));
    const next = { width: side(box.width), height: side(box.height) };
    if (next.width === size.width && next.height === size.height) return;
    size = next;
    canvas.width = next.width;
    canvas.height = next.height;
    resized();
  };
  new ResizeObserver(fit).observe(canvas);
  fit();
  return { size: () => size };
}
