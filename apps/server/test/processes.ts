import { type ChildProcess, spawn } from 'node:child_process';
import { createServer } from 'node:net';
import { fileURLToPath } from 'node:url';

export const serverDir = fileURLToPath(new URL('..', import.meta.url));

/** A spawned child with everything it printed so far. */
export interface Spawned {
  child: ChildProcess;
  output: () => string;
  /** Resolves with the exit code (null when killed by a signal). */
  exited: Promise<number | null>;
}

const children: Spawned[] = [];

export function freePort(): Promise<number> {
  return new Promise((resolve, reject) => {
    const probe = createServer();
    probe.once('error', reject);
    probe.listen(0, '127.0.0.1', () => {
      const address = probe.address();
      probe.close(() => resolve(typeof address === 'object' && address ? address.port : 0));
    });
  });
}

/** Spawns a child; `ready` resolves with the first match of `pattern` in its output. */
export function start(
  command: string,
  args: string[],
  pattern: RegExp,
  env: NodeJS.ProcessEnv = {},
): { spawned: Spawned; ready: Promise<string> } {
  const child = spawn(command, args, { cwd: serverDir, env: { ...process.env, ...env }, stdio: 'pipe' });
  let output = '';
  const exited = new Promise<number | null>((resolve) => child.once('exit', (code) => resolve(code)));
  const spawned: Spawned = { child, output: () => output, exited };
  children.push(spawned);
  const ready = new Promise<string>((resolve, reject) => {
    const timer = setTimeout(
      () => reject(new Error(`${command} did not start within 90 s:\n${output}`)),
      90_000,
    );
    const onData = (chunk: Buffer) => {
      output += chunk.toString();
      const match = pattern.exec(output);
      if (match) {
        clearTimeout(timer);
        resolve(match[1] ?? match[0]);
      }
    };
    child.stdout?.on('data', onData);
    child.stderr?.on('data', onData);
    child.once('error', (error) => reject(error));
    void exited.then((code) => reject(new Error(`${command} exited with ${code}:\n${output}`)));
  });
  return { spawned, ready };
}

/** The game server CLI from source (tsx), JSON logs at info; resolves with its URL. */
export function startGameProcess(
  args: string[],
  env: NodeJS.ProcessEnv = {},
): { spawned: Spawned; ready: Promise<string> } {
  // tsx as a loader inside one node process (not the tsx runner, which sits between the test and
  // the server and answers signals itself), so SIGTERM and the exit code are the server's own.
  return start(
    process.execPath,
    ['--import', 'tsx', '--conditions=source', 'src/cli.ts', '--log-format', 'json', ...args],
    /listening on (http:\/\/[\d.:]+)/,
    {
      TSX_TSCONFIG_PATH: 'tsconfig.tsx.json',
      LOG_LEVEL: 'info',
      GAME_DIR: '/nonexistent',
      DOCS_DIR: '/nonexistent',
      ...env,
    },
  );
}

/** Every JSON log line a child printed. */
export function logLines(spawned: Spawned): Array<Record<string, unknown>> {
  return spawned
    .output()
    .split('\n')
    .filter((line) => line.startsWith('{'))
    .map((line) => JSON.parse(line) as Record<string, unknown>);
}

/** Stops every child still running (SIGTERM, then SIGKILL after 3 s). */
export async function stopAll(): Promise<void> {
  for (const { child, exited } of children.splice(0).reverse()) {
    if (child.exitCode !== null || child.signalCode !== null) continue;
    child.kill('SIGTERM');
    await Promise.race([exited, new Promise((resolve) => setTimeout(resolve, 3000))]);
    if (child.exitCode === null && child.signalCode === null) child.kill('SIGKILL');
  }
}
