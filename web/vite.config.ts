import { createHash } from 'node:crypto';
import { fileURLToPath } from 'node:url';
import { defineConfig, type Plugin } from 'vitest/config';

/**
 * The page fetches nothing but its own files: scripts and the wasm module from its origin, no
 * inline code. 'wasm-unsafe-eval' lets the worker compile the core.
 */
export const CONTENT_SECURITY_POLICY = [
  "default-src 'self'",
  "script-src 'self' 'wasm-unsafe-eval'",
  "worker-src 'self'",
  "connect-src 'self'",
  "img-src 'self' data: blob:",
  "style-src 'self'",
  "object-src 'none'",
  "base-uri 'none'",
  "form-action 'none'",
].join('; ');

/** Puts the policy into the page itself, so that it holds on any static host. */
function contentSecurityPolicy(): Plugin {
  return {
    name: 'physmorph-csp',
    transformIndexHtml: () => [
      {
        tag: 'meta',
        attrs: { 'http-equiv': 'Content-Security-Policy', content: CONTENT_SECURITY_POLICY },
        injectTo: 'head-prepend',
      },
    ],
  };
}

const sha256 = (text: string) => `'sha256-${createHash('sha256').update(text).digest('base64')}'`;

/**
 * The single-file build: the entry script and style are inlined into index.html (the worker
 * and its wasm are already inlined as Blob and data URLs by `spawn-inline.ts`), and the
 * policy allows exactly those inline blocks by their hashes, and nothing remote.
 */
function singleFile(): Plugin {
  return {
    name: 'physmorph-single-file',
    enforce: 'post',
    generateBundle(_options, bundle) {
      const html = bundle['index.html'];
      if (html?.type !== 'asset' || typeof html.source !== 'string') {
        this.error('the single-file build needs index.html');
      }
      let page = html.source;
      const scripts: string[] = [];
      const styles: string[] = [];
      for (const [name, item] of Object.entries(bundle)) {
        const ref = new RegExp(
          `<(script|link)[^>]*(?:src|href)="\\./${name.replace(/[.]/g, '\\.')}"[^>]*>(?:</script>)?`,
        );
        if (!ref.test(page)) continue;
        if (item.type === 'chunk') {
          // `</script` inside the code would end the element early.
          const code = item.code.replace(/<\/script/gi, '<\\/script');
          scripts.push(code);
          page = page.replace(ref, () => `<script type="module">${code}</script>`);
        } else if (typeof item.source === 'string') {
          styles.push(item.source);
          page = page.replace(ref, () => `<style>${item.source as string}</style>`);
        }
        delete bundle[name];
      }
      const policy = [
        "default-src 'none'",
        `script-src ${scripts.map(sha256).join(' ')} 'wasm-unsafe-eval'`,
        `style-src ${styles.map(sha256).join(' ') || "'none'"}`,
        'worker-src blob: data:',
        'connect-src data:',
        'img-src data: blob:',
        "object-src 'none'",
        "base-uri 'none'",
        "form-action 'none'",
      ].join('; ');
      page = page.replace(
        '<head>',
        `<head>\n    <meta http-equiv="Content-Security-Policy" content="${policy}" />`,
      );
      html.source = page.replace(/\s*<link rel="icon"[^>]*>/, '');
    },
  };
}

// Headers cover what the meta tag cannot: the worker script is governed by its own response.
const headers = { 'Content-Security-Policy': CONTENT_SECURITY_POLICY };
const page = (name: string) => fileURLToPath(new URL(`./${name}.html`, import.meta.url));

export default defineConfig(({ mode }) => {
  const single = mode === 'singlefile';
  return {
    // Relative URLs: the built page works from any folder of any host.
    base: './',
    plugins: single ? [singleFile()] : [contentSecurityPolicy()],
    resolve: single
      ? {
          alias: [
            {
              find: /^\.\/spawn$/,
              replacement: fileURLToPath(new URL('./src/spawn-inline.ts', import.meta.url)),
            },
          ],
        }
      : {},
    // A module worker cannot start from a Blob URL of a file:// page (an opaque origin); a
    // classic one holds no chunks, so the video muxer it imports on demand is inlined there.
    worker: single
      ? { format: 'iife', rollupOptions: { output: { inlineDynamicImports: true } } }
      : { format: 'es' },
    build: single
      ? {
          target: 'es2022',
          outDir: 'dist-single',
          assetsInlineLimit: () => true,
          modulePreload: false,
          rollupOptions: { input: page('index') },
        }
      : {
          target: 'es2022',
          rollupOptions: {
            input: {
              index: page('index'),
              embed: page('embed'),
              demo: page('demo'),
              bench: page('bench'),
            },
          },
        },
    server: { host: '127.0.0.1', headers },
    preview: { host: '127.0.0.1', headers },
    test: { include: ['src/**/*.test.ts'], environment: 'node' },
  };
});
