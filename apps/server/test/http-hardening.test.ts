import { mkdirSync, mkdtempSync, writeFileSync } from 'node:fs';
import { createServer, get, type Server } from 'node:http';
import type { AddressInfo } from 'node:net';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import type { RoomListing } from '@decla-red/game-core';
import express from 'express';
import { afterEach, describe, expect, it } from 'vitest';
import { type InstalledRoutes, installRoutes, type RouteOptions } from '../src/http/routes.js';

let server: Server | undefined;
let routes: InstalledRoutes | undefined;
afterEach(async () => {
  routes?.feed.close();
  await new Promise((resolve) => (server ? server.close(resolve) : resolve(undefined)));
  server = undefined;
});

/** Routes on a bare Express app (no Colyseus): the HTTP layer alone. */
async function serve(options: Partial<RouteOptions>): Promise<string> {
  const app = express();
  routes = installRoutes(app, { gameDir: null, docsDir: null, serverName: 'test', ...options });
  server = createServer(app);
  await new Promise<void>((resolve) => server?.listen(0, '127.0.0.1', resolve));
  return `http://127.0.0.1:${(server.address() as AddressInfo).port}`;
}

const listing: RoomListing[] = [];

/** GET with the path sent exactly as written. */
function rawGet(url: string, path: string): Promise<{ status: number; body: string }> {
  return new Promise((resolve, reject) => {
    const request = get(`${url}/`, { path }, (response) => {
      let body = '';
      response.on('data', (chunk: Buffer) => {
        body += chunk.toString();
      });
      response.on('end', () => resolve({ status: response.statusCode ?? 0, body }));
    });
    request.on('error', reject);
  });
}

async function readUntil(reader: ReadableStreamDefaultReader<Uint8Array>, pattern: RegExp): Promise<string> {
  let seen = '';
  while (!pattern.test(seen)) {
    const { value, done } = await reader.read();
    if (done) return `${seen}<end>`;
    seen += new TextDecoder().decode(value);
  }
  return seen;
}

describe('HTTP hardening', () => {
  it('shares one poller between room streams, caps them and ends them on close', async () => {
    let queries = 0;
    const url = await serve({
      streamIntervalMs: 200,
      maxStreams: 5,
      queryRooms: async () => {
        queries++;
        return listing;
      },
    });
    const readers = [];
    for (let i = 0; i < 5; i++) {
      const response = await fetch(`${url}/rooms/stream`);
      const reader = response.body?.getReader();
      if (!reader) throw new Error('no body');
      expect(await readUntil(reader, /event: rooms\ndata: \[\]/)).toContain('event: rooms');
      readers.push(reader);
    }
    const before = queries;
    await new Promise((resolve) => setTimeout(resolve, 1000));
    // One query per 200 ms interval for all five streams, not five.
    expect(queries - before).toBeGreaterThanOrEqual(3);
    expect(queries - before).toBeLessThanOrEqual(7);
    expect(queries).toBeLessThanOrEqual(before + 7);
    const refused = await fetch(`${url}/rooms/stream`);
    expect(refused.status).toBe(503);
    expect(await refused.json()).toEqual({ error: expect.stringMatching(/too many open room streams/) });
    routes?.feed.close();
    for (const reader of readers) expect(await readUntil(reader, /(?!)/)).toMatch(/<end>$/);
  });

  it('answers a failing listing with 503 JSON, no stack trace', async () => {
    const url = await serve({
      queryRooms: () => Promise.reject(new Error('Connection is closed.')),
    });
    for (const path of ['/rooms', '/state']) {
      const response = await fetch(`${url}${path}`);
      expect(response.status).toBe(503);
      expect(response.headers.get('content-type')).toContain('application/json');
      const text = await response.text();
      expect(JSON.parse(text)).toEqual({ error: 'room listing unavailable' });
      expect(text).not.toMatch(/at |Connection is closed/);
    }
    const health = await fetch(`${url}/health`);
    expect(health.status).toBe(503);
    expect(await health.json()).toMatchObject({ ok: false, reason: expect.stringMatching(/listing failed/) });
    const unknown = await fetch(`${url}/nope`, { method: 'POST' });
    expect(unknown.status).toBe(404);
    expect(await unknown.json()).toEqual({ error: 'not found' });
  });

  it('reports a known degradation on /health with its reason', async () => {
    let problem: string | null = 'Redis is unreachable (driver connection down)';
    const url = await serve({ queryRooms: async () => listing, problem: () => problem });
    const down = await fetch(`${url}/health`);
    expect(down.status).toBe(503);
    expect(await down.json()).toEqual({ ok: false, name: 'test', rooms: 0, reason: problem });
    problem = null;
    const up = await fetch(`${url}/health`);
    expect(up.status).toBe(200);
    expect(await up.json()).toEqual({ ok: true, name: 'test', rooms: 0 });
  });

  it('protects /metrics with a bearer token when one is set', async () => {
    const url = await serve({ metricsToken: 'a-long-enough-secret' });
    expect((await fetch(`${url}/metrics`)).status).toBe(401);
    const wrong = await fetch(`${url}/metrics`, { headers: { authorization: 'Bearer nope' } });
    expect(wrong.status).toBe(401);
    const right = await fetch(`${url}/metrics`, {
      headers: { authorization: 'Bearer a-long-enough-secret' },
    });
    expect(right.status).toBe(200);
    expect(await right.text()).toMatch(/^# HELP decla_/m);
  });

  it('serves files inside the game folder only: encoded traversal answers 404', async () => {
    const base = mkdtempSync(join(tmpdir(), 'decla-static-'));
    mkdirSync(join(base, 'dist'));
    mkdirSync(join(base, 'dist-x'));
    writeFileSync(join(base, 'dist', 'index.html'), '<title>game</title>');
    writeFileSync(join(base, 'dist', 'app.js'), 'console.log(1)');
    writeFileSync(join(base, 'dist-x', 'secret.txt'), 'secret');
    writeFileSync(join(base, 'secret.txt'), 'secret');
    const url = await serve({ gameDir: join(base, 'dist'), docsDir: join(base, 'dist') });
    expect(await (await fetch(`${url}/app.js`)).text()).toBe('console.log(1)');
    for (const path of [
      '/..%2fdist-x/secret.txt',
      '/..%2Fsecret.txt',
      '/%2e%2e/dist-x/secret.txt',
      '/%2E%2E%2Fsecret.txt',
      '/%252e%252e/dist-x/secret.txt',
      '/..%252fdist-x/secret.txt',
      '/..%5csecret.txt',
      '/docs/..%2fdist-x/secret.txt',
    ]) {
      // Raw requests: fetch would normalise %2e%2e before sending it.
      const response = await rawGet(url, path);
      expect(response.status, path).toBe(404);
      expect(response.body, path).not.toContain('secret');
    }
  });
});
