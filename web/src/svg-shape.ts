/**
 * Outlines from SVG, read by the browser's own SVG engine (issue #22): a document's first
 * closed outline (a path's first subpath ended by Z, or a rect, circle, ellipse or polygon),
 * or the element of a given id, or a bare path string. The outline is sampled densely along
 * its length with every transform and the viewBox applied, in the document's user units; the
 * core spaces the nodes evenly along it (the `outline` call, core/src/io/outline.rs), as the
 * CLI's usvg reader does. Unlike the CLI, a path whose first subpath is open is passed over
 * for the next element: a later subpath's relative start cannot be read without parsing `d`.
 */

import './svg-outline.css';

/** Points sampled along the outline: a circle's 4096 chords fall short of it by
 * 1 − cos(π / 4096) ≈ 3e-7 of its radius, far below a node's rounding. */
export const OUTLINE_SAMPLES = 4096;

/** Largest SVG text read, characters (the core's bound for the CLI, io/svg.rs). */
export const MAX_SVG_CHARS = 8 << 20;

const SVG_NS = 'http://www.w3.org/2000/svg';
const CLOSED = 'path, rect, circle, ellipse, polygon';

/** What a text given as a shape is: an SVG document, path data, or neither. */
export function svgKind(text: string): 'document' | 'path' | null {
  const t = text.trimStart();
  if (/^(<\?xml[^>]*>\s*)?(<!--[\s\S]*?-->\s*)*(<!DOCTYPE[^>]*>\s*)?<svg[\s>]/i.test(t))
    return 'document';
  if (/^[Mm]\s*[-+.\d]/.test(t)) return 'path';
  return null;
}

/** The outline of path data `d` (a path's `d` attribute), x₀, y₀, x₁, y₁, … */
export function outlineOfPath(d: string): Float64Array<ArrayBuffer> {
  const escaped = d.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/"/g, '&quot;');
  return outlineOfSvg(`<svg xmlns="${SVG_NS}"><path d="${escaped}"/></svg>`);
}

/** The outline of SVG document `text`: the element of id `id`, or the first closed one. */
export function outlineOfSvg(text: string, id?: string): Float64Array<ArrayBuffer> {
  if (text.length > MAX_SVG_CHARS)
    throw new Error(`the SVG has ${text.length} characters, more than the ${MAX_SVG_CHARS} read`);
  const parsed = new DOMParser().parseFromString(text, 'image/svg+xml');
  const error = parsed.querySelector('parsererror');
  const root = parsed.documentElement;
  if (error || root.namespaceURI !== SVG_NS || root.localName !== 'svg') {
    const why = (error?.textContent ?? 'its root is not <svg>').split('\n')[0];
    throw new Error(`the SVG cannot be read: ${why} (give a well-formed SVG document)`);
  }
  // Only geometry and its transforms are needed: nothing that runs, loads or renders text.
  for (const e of root.querySelectorAll('script, foreignObject, image, use, style, text'))
    e.remove();
  for (const e of [root, ...root.querySelectorAll('*')])
    for (const a of [...e.attributes])
      if (/^on/i.test(a.name) || /href$/i.test(a.name)) e.removeAttribute(a.name);
  // Laid out, off screen and unseen, so that the engine resolves lengths and transforms.
  const host = document.createElement('div');
  host.setAttribute('aria-hidden', 'true');
  host.className = 'svg-outline-host';
  const svg = document.importNode(root, true) as unknown as SVGSVGElement;
  // A document sized by its viewBox alone is as large as the box, as usvg takes it (in a
  // box of no size the browser would scale it to nothing).
  const box = svg.viewBox.baseVal;
  if (box.width > 0 && box.height > 0) {
    if (!svg.hasAttribute('width')) svg.setAttribute('width', String(box.width));
    if (!svg.hasAttribute('height')) svg.setAttribute('height', String(box.height));
  }
  host.append(svg);
  document.body.append(host);
  try {
    const candidates = id
      ? [svg.getElementById(id)].filter((e) => e !== null)
      : [...svg.querySelectorAll(CLOSED)];
    if (id && candidates.length === 0)
      throw new Error(`the SVG has no element with id “${id}” (check the id, or give none)`);
    for (const e of candidates) {
      const outline = closedOutline(e);
      if (outline) return outline;
    }
    throw new Error(
      'the SVG has no closed path (close an outline with Z, or draw it with rect, circle, ellipse or polygon)',
    );
  } finally {
    host.remove();
  }
}

/** The element's closed outline, densely sampled in the document's user units, or null. */
function closedOutline(e: Element): Float64Array<ArrayBuffer> | null {
  if (!(e instanceof SVGGeometryElement)) return null;
  let geometry: SVGGeometryElement = e;
  let temporary: SVGPathElement | null = null;
  if (e instanceof SVGPathElement) {
    // The first subpath, which must end by Z: everything up to its Z.
    const first = /^\s*[Mm][^Mm]*?[Zz]/.exec(e.getAttribute('d') ?? '')?.[0];
    if (!first) return null;
    temporary = document.createElementNS(SVG_NS, 'path');
    temporary.setAttribute('d', first);
    const transform = e.getAttribute('transform');
    if (transform) temporary.setAttribute('transform', transform);
    e.after(temporary);
    geometry = temporary;
  }
  try {
    const length = geometry.getTotalLength();
    const matrix = geometry.getCTM() ?? new DOMMatrix();
    if (!(length > 0) || !Number.isFinite(length)) return null;
    const xy = new Float64Array(2 * OUTLINE_SAMPLES);
    for (let k = 0; k < OUTLINE_SAMPLES; k++) {
      const at = geometry.getPointAtLength((length * k) / OUTLINE_SAMPLES);
      const p = new DOMPoint(at.x, at.y).matrixTransform(matrix);
      xy[2 * k] = p.x;
      xy[2 * k + 1] = p.y;
    }
    return xy;
  } finally {
    temporary?.remove();
  }
}
