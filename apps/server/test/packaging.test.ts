import { type ChildProcess, execFile, spawn } from 'node:child_process';
import { copyFile, mkdtemp, readdir, readFile, rm, writeFile } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { promisify } from 'node:util';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';

// Proves what a stranger gets from the registry: the packed tarballs (what `pnpm publish` uploads),
// installed with npm into a fresh project outside the workspace, hosting GameRoom next to a room of
// their own. Needs the packages built (`pnpm run build`, which the test command runs first).
const run = promisify(execFile);
const here = dirname(fileURLToPath(import.meta.url));
const root = join(here, '../../..');
const packages = { '@decla-red/game-core': 'libs/game-core', '@decla-red/server': 'apps/server' };
const versions = { core: '0.18.17', schema: '5.0.34', transport: '0.18.4', sdk: '0.18.4' };

let dir = '';
let server: ChildProcess | undefined;

async function pack(folder: string, into: string): Promise<string> {
  const { stdout } = await run('pnpm', ['pack', '--pack-destination', into], { cwd: join(root, folder) });
  const file = stdout.trim().split('\n').pop();
  if (!file?.endsWith('.tgz')) throw new Error(`pnpm pack printed no tarball: ${stdout}`);
  return file;
}

beforeAll(async () => {
  dir = await mkdtemp(join(tmpdir(), 'decla-red-consumer-'));
  const dependencies: Record<string, string> = {
    '@colyseus/core': versions.core,
    '@colyseus/schema': versions.schema,
    '@colyseus/ws-transport': versions.transport,
    '@colyseus/sdk': versions.sdk,
  };
  for (const [name, folder] of Object.entries(packages)) {
    const manifest = JSON.parse(await readFile(join(root, folder, 'package.json'), 'utf8')) as {
      main: string;
    };
    await readFile(join(root, folder, manifest.main)).catch(() => {
      throw new Error(`${name} is not built: run \`pnpm run build\` first`);
    });
    dependencies[name] = `file:${await pack(folder, dir)}`;
  }
  const app = { name: 'stranger-colyseus-app', private: true, type: 'module', dependencies };
  await writeFile(join(dir, 'package.json'), JSON.stringify(app, null, 2));
  for (const file of await readdir(join(here, 'consumer')))
    await copyFile(join(here, 'consumer', file), join(dir, file));
  await run('npm', ['install', '--no-audit', '--no-fund', '--prefer-offline', '--loglevel=error'], {
    cwd: dir,
    timeout: 240_000,
  });
}, 300_000);

afterAll(async () => {
  server?.kill('SIGTERM');
  if (dir) await rm(dir, { recursive: true, force: true });
});

describe('the published packages in a stranger’s Colyseus project', () => {
  it('ship no workspace protocols, declare Colyseus as peers and keep one schema copy', async () => {
    for (const name of Object.keys(packages)) {
      const manifest = JSON.parse(await readFile(join(dir, 'node_modules', name, 'package.json'), 'utf8'));
      expect(manifest.private).toBeUndefined();
      expect(JSON.stringify(manifest.dependencies ?? {})).not.toMatch(/workspace:|catalog:/);
      expect(manifest.peerDependencies['@colyseus/schema']).toBeDefined();
      // Published exports point at built JavaScript only.
      expect(JSON.stringify(manifest.exports)).not.toContain('source');
    }
    const { stdout } = await run('npm', ['ls', '@colyseus/schema', '--all', '--parseable'], { cwd: dir });
    const copies = new Set(
      stdout
        .trim()
        .split('\n')
        .filter((line) => line.includes('@colyseus/schema')),
    );
    expect([...copies]).toEqual([join(dir, 'node_modules/@colyseus/schema')]);
  });

  it('hosts GameRoom beside the stranger’s own room; an SDK client joins, sees state and fires', async () => {
    server = spawn(process.execPath, ['server.mjs'], { cwd: dir, stdio: ['ignore', 'pipe', 'pipe'] });
    let errors = '';
    server.stderr?.on('data', (chunk: Buffer) => {
      errors += chunk.toString();
    });
    const port = await new Promise<string>((resolve, reject) => {
      let out = '';
      server?.stdout?.on('data', (chunk: Buffer) => {
        out += chunk.toString();
        const match = /port (\d+)/.exec(out);
        if (match?.[1]) resolve(match[1]);
      });
      server?.once('exit', (code) => reject(new Error(`server exited (${code}): ${errors}`)));
    });
    const { stdout } = await run(process.execPath, ['client.mjs', port], { cwd: dir, timeout: 30_000 });
    const result = JSON.parse(stdout.trim().split('\n').pop() ?? '{}');
    expect(result.echo).toMatch(/: hello$/);
    expect(result.players).toEqual(['stranger']);
    expect(result.seesOwnCharacter).toBe(true);
    expect(result.shot).toBe('shot');
    expect(result.projectiles).toBeGreaterThan(0);
    const exited = new Promise((resolve) => server?.once('exit', resolve));
    server.kill('SIGTERM');
    await exited;
    server = undefined;
    expect(errors).not.toMatch(/Error|unhandled/i);
  }, 60_000);
});
