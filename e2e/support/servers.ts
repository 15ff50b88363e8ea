import { type ChildProcess, spawn } from 'node:child_process';
import { resolve } from 'node:path';
import { preview } from 'vite';

/** A started server: its base URL and how to stop it. */
export interface RunningServer {
  /** Base URL ending in `/`, e.g. `http://127.0.0.1:41234/`. */
  readonly baseUrl: string;
  /** Absolute URL of a path relative to the base. */
  url(path?: string): string;
  stop(): Promise<void>;
}

const e2eRoot = resolve(import.meta.dirname, '..');
export const workspaceRoot = resolve(e2eRoot, '..');

function running(baseUrl: string, stop: () => Promise<void>): RunningServer {
  return { baseUrl, url: (path = '') => new URL(path.replace(/^\//, ''), baseUrl).href, stop };
}

/** Serves the built test pages (`e2e/dist`, from `vite build` in e2e/) on a free 127.0.0.1 port. */
export async function startPreview(): Promise<RunningServer> {
  const server = await preview({
    root: resolve(e2eRoot, 'pages'),
    configFile: resolve(e2eRoot, 'vite.config.ts'),
    logLevel: 'error',
    preview: { host: '127.0.0.1', port: 0, strictPort: false, open: false },
  });
  const address = server.httpServer.address();
  if (address === null || typeof address === 'string') throw new Error('e2e: preview server has no port');
  return running(`http://127.0.0.1:${address.port}/`, async () => {
    await server.close();
  });
}

/**
 * Starts the built game server (`apps/server/dist/cli.js`) on a free port and waits for its
 * `listening on http://…` line. Extra CLI flags and environment variables are passed through.
 */
export async function startGameServer(
  args: readonly string[] = [],
  env: Record<string, string> = {},
): Promise<RunningServer> {
  const cli = resolve(workspaceRoot, 'apps/server/dist/cli.js');
  const child: ChildProcess = spawn(process.execPath, [cli, '--port', '0', ...args], {
    cwd: workspaceRoot,
    env: { ...process.env, ...env, PORT: '0', HOST: '127.0.0.1' },
    stdio: ['ignore', 'pipe', 'pipe'],
  });
  let output = '';
  const baseUrl = await new Promise<string>((resolveUrl, reject) => {
    const timer = setTimeout(() => reject(new Error(`e2e: game server did not start:\n${output}`)), 30_000);
    const onData = (chunk: Buffer) => {
      output += chunk.toString();
      const match = /listening on (http:\/\/[\d.:a-z]+)/i.exec(output);
      if (match?.[1]) {
        clearTimeout(timer);
        resolveUrl(`${match[1].replace('0.0.0.0', '127.0.0.1')}/`);
      }
    };
    child.stdout?.on('data', onData);
    child.stderr?.on('data', onData);
    child.once('exit', (code) => {
      clearTimeout(timer);
      reject(new Error(`e2e: game server exited with ${code}:\n${output}`));
    });
  });
  return running(baseUrl, async () => {
    if (child.exitCode !== null) return;
    const exited = new Promise<void>((done) => child.once('exit', () => done()));
    child.kill('SIGTERM');
    const timer = setTimeout(() => child.kill('SIGKILL'), 5_000);
    await exited;
    clearTimeout(timer);
  });
}
