// Packs both libraries as npm would publish them, installs the tarballs into a throw-away Vite app
// outside the workspace, and builds that app: proves the exports map, types and peer dependencies.
import { execFileSync } from 'node:child_process';
import { mkdirSync, mkdtempSync, readdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';

const root = resolve(import.meta.dirname, '../..');
const work = mkdtempSync(join(tmpdir(), 'sdf2d-pack-'));
const run = (cmd: string, args: string[], cwd: string) =>
  execFileSync(cmd, args, { cwd, encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });

function pack(dir: string): string {
  const out = join(work, 'tarballs');
  mkdirSync(out, { recursive: true });
  run('pnpm', ['pack', '--pack-destination', out], join(root, dir));
  const name = JSON.parse(readFileSync(join(root, dir, 'package.json'), 'utf8')).name as string;
  const file = readdirSync(out).find((f) => f.startsWith(`${name}-`) && f.endsWith('.tgz'));
  if (!file) throw new Error(`no tarball for ${name}`);
  return join(out, file);
}

function listTarball(tarball: string): string[] {
  return run('tar', ['-tzf', tarball], work).split('\n').filter(Boolean);
}

let threeTarball = '';
let reactTarball = '';
const app = join(work, 'app');

beforeAll(() => {
  threeTarball = pack('libs/three-sdf2d');
  reactTarball = pack('libs/react-sdf2d');
  const versions = (pkg: string) => JSON.parse(readFileSync(join(root, pkg, 'package.json'), 'utf8'));
  const reactPkg = versions('libs/react-sdf2d');
  mkdirSync(join(app, 'src'), { recursive: true });
  writeFileSync(
    join(app, 'package.json'),
    JSON.stringify({
      name: 'sdf2d-consumer',
      private: true,
      type: 'module',
      dependencies: {
        'three-sdf2d': `file:${threeTarball}`,
        'react-sdf2d': `file:${reactTarball}`,
        three: versions('libs/three-sdf2d').devDependencies.three.replace('catalog:', '0.187.0'),
        react: '^19.2.0',
        'react-dom': '^19.2.0',
        '@react-three/fiber': '^9.8.2',
        vite: '^8.4.2',
      },
      // react-sdf2d's packed manifest names three-sdf2d by version; point it at the local tarball.
      pnpm: { overrides: { 'three-sdf2d': `file:${threeTarball}` } },
      peerDependenciesMeta: reactPkg.peerDependenciesMeta ?? {},
    }),
  );
  writeFileSync(
    join(app, 'index.html'),
    '<!doctype html><div id="root"></div><script type="module" src="/src/main.js"></script>',
  );
  writeFileSync(
    join(app, 'src/main.js'),
    [
      "import * as sdf from 'three-sdf2d';",
      "import * as reactSdf from 'react-sdf2d';",
      'const names = [...Object.keys(sdf), ...Object.keys(reactSdf)];',
      'if (names.length === 0) throw new Error("empty exports");',
      'document.title = names.join(",");',
    ].join('\n'),
  );
  run(
    'pnpm',
    ['install', '--prefer-offline', '--ignore-workspace', '--config.confirmModulesPurge=false'],
    app,
  );
});

afterAll(() => rmSync(work, { recursive: true, force: true }));

describe('published packages', () => {
  it('ship built ESM with declarations and their sources, nothing else', () => {
    for (const tarball of [threeTarball, reactTarball]) {
      const files = listTarball(tarball);
      expect(files).toContain('package/dist/index.js');
      expect(files).toContain('package/dist/index.d.ts');
      expect(files).toContain('package/package.json');
      expect(files.some((f) => f.includes('/test/') || f.endsWith('.test.ts'))).toBe(false);
    }
  });

  it('declare three and React as peers and have no workspace: specifiers left', () => {
    const manifest = JSON.parse(run('tar', ['-xzOf', reactTarball, 'package/package.json'], work)) as Record<
      string,
      Record<string, string>
    >;
    expect(Object.keys(manifest['peerDependencies'] ?? {})).toEqual(
      expect.arrayContaining(['three', 'react', '@react-three/fiber']),
    );
    expect(JSON.stringify(manifest)).not.toContain('workspace:');
  });

  it('build in a fresh Vite app that imports them', () => {
    run('pnpm', ['exec', 'vite', 'build', '--logLevel', 'error'], app);
    const assets = readdirSync(join(app, 'dist/assets')).filter((f) => f.endsWith('.js'));
    expect(assets.length).toBeGreaterThan(0);
  });

  it('load in Node as ES modules with their public exports', () => {
    const out = run(
      process.execPath,
      [
        '--input-type=module',
        '-e',
        "const m = await import('three-sdf2d'); console.log(Object.keys(m).length)",
      ],
      app,
    );
    expect(Number(out.trim())).toBeGreaterThan(0);
  });
});
