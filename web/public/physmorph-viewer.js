// @ts-check
// <physmorph-viewer>: a live morph in any page with one script tag.
//
//   <script type="module" src="physmorph-viewer.js"></script>
//   <physmorph-viewer example="circle-to-ellipse" autoplay controls></physmorph-viewer>
//
// The element shows the embed page (embed.html, beside this script) in a frame of its own, so
// that the host page's scripts, styles and policy and the viewer's stay apart. Attributes:
// example, data (a same-origin URL of a physmorph-session/1 file), shape-a and shape-b (two
// SVG paths' d, the shapes morphed) with nodes, color, autoplay, controls, width and height,
// and any morph parameter as param-NAME (param-k="2").

const SHAPE_ATTRIBUTES = ['example', 'data', 'shape-a', 'shape-b', 'nodes', 'color'];
const ATTRIBUTES = [...SHAPE_ATTRIBUTES, 'autoplay', 'controls', 'width', 'height'];
const base = new URL('./embed.html', import.meta.url);

class PhysmorphViewer extends HTMLElement {
  static get observedAttributes() {
    return ATTRIBUTES;
  }

  constructor() {
    super();
    const root = this.attachShadow({ mode: 'open' });
    this.frame = document.createElement('iframe');
    this.frame.style.border = '0';
    this.frame.style.display = 'block';
    this.frame.title = 'physmorph: a morph computed in your browser';
    root.append(this.frame);
  }

  connectedCallback() {
    this.update();
  }

  attributeChangedCallback() {
    this.update();
  }

  /** The embed page's URL for the current attributes. */
  url() {
    const url = new URL(base);
    for (const name of SHAPE_ATTRIBUTES) {
      const value = this.getAttribute(name);
      if (value !== null) url.searchParams.set(name, value);
    }
    url.searchParams.set('autoplay', this.hasAttribute('autoplay') ? '1' : '0');
    url.searchParams.set('controls', this.hasAttribute('controls') ? '1' : '0');
    for (const { name, value } of this.attributes) {
      if (name.startsWith('param-')) url.searchParams.set(name.slice(6).replace(/-/g, '_'), value);
    }
    return url.href;
  }

  update() {
    const frame = /** @type {HTMLIFrameElement} */ (this.frame);
    frame.width = this.getAttribute('width') ?? '480';
    frame.height = this.getAttribute('height') ?? '440';
    const url = this.url();
    if (frame.src !== url) frame.src = url;
  }
}

if (!customElements.get('physmorph-viewer'))
  customElements.define('physmorph-viewer', PhysmorphViewer);
