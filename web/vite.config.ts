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
  "img-src 'self'",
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

// Headers cover what the meta tag cannot: the worker script is governed by its own response.
const headers = { 'Content-Security-Policy': CONTENT_SECURITY_POLICY };

export default defineConfig({
  // Relative URLs: the built page works from any folder of any host.
  base: './',
  plugins: [contentSecurityPolicy()],
  worker: { format: 'es' },
  build: { target: 'es2022' },
  server: { host: '127.0.0.1', headers },
  preview: { host: '127.0.0.1', headers },
  test: { include: ['src/**/*.test.ts'], environment: 'node' },
});
