#!/usr/bin/env node
// Minimal entry until the game room lands: serves the built game client and docs on one port.
import { createServer } from 'node:http';
import { serveStatic } from './http/static.js';

const port = Number(process.env['PORT'] ?? process.argv[process.argv.indexOf('--port') + 1] ?? 3000);
const host = process.env['HOST'] ?? '127.0.0.1';
const server = createServer((req, res) => {
  if (req.url === '/health') {
    res.writeHead(200, { 'content-type': 'application/json' }).end('{"ok":true}');
    return;
  }
  serveStatic(req, res);
});
server.listen(Number.isFinite(port) ? port : 3000, host, () => {
  const address = server.address();
  const actual = typeof address === 'object' && address ? address.port : port;
  console.log(`decla.red listening on http://${host}:${actual}`);
});
