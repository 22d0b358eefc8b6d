// Serves the built page (dist/) on 127.0.0.1 and prints its URL alone on a line.
// PORT chooses the port (0: any free one); Ctrl-C stops it.

import { fileURLToPath } from 'node:url';
import { preview } from 'vite';

const DEFAULT_PORT = 4173;

const port =
  process.env.PORT === undefined || process.env.PORT === ''
    ? DEFAULT_PORT
    : Number(process.env.PORT);
if (!Number.isInteger(port) || port < 0 || port > 65535) {
  console.error(`error: PORT=${process.env.PORT} is not a port number (use 0 to 65535)`);
  process.exit(2);
}

try {
  const server = await preview({
    root: fileURLToPath(new URL('..', import.meta.url)),
    configFile: fileURLToPath(new URL('../vite.config.ts', import.meta.url)),
    preview: { port, strictPort: true, open: false },
    logLevel: 'warn',
  });
  const address = server.httpServer.address();
  const actual = typeof address === 'object' && address !== null ? address.port : port;
  console.log(`physmorph is served at:`);
  console.log(`http://127.0.0.1:${actual}/`);
  for (const signal of /** @type {const} */ (['SIGINT', 'SIGTERM'])) {
    process.on(signal, () => server.close().then(() => process.exit(0)));
  }
} catch (thrown) {
  const message = thrown instanceof Error ? thrown.message : String(thrown);
  console.error(
    `error: cannot serve the page: ${message} (is another server using port ${port}? set PORT=)`,
  );
  process.exit(1);
}
