import { describe, expect, it } from 'vitest';
import { ConfigError, resolveRoomOptions, worldSizeFor } from '../src/config/room-options.js';
import { parseServerConfig, usage } from '../src/config/server-config.js';

function problemsOf(fn: () => unknown): readonly string[] {
  try {
    fn();
  } catch (error) {
    if (error instanceof ConfigError) return error.problems;
    throw error;
  }
  throw new Error('expected a ConfigError');
}

describe('parseServerConfig', () => {
  it('takes a public address for proxied processes and rejects one with a scheme', () => {
    expect(parseServerConfig([], {}).publicAddress).toBeNull();
    expect(parseServerConfig(['--public-address', 'play.example.com/p1'], {}).publicAddress).toBe(
      'play.example.com/p1',
    );
    expect(parseServerConfig([], { PUBLIC_ADDRESS: '10.0.0.2:3001' }).publicAddress).toBe('10.0.0.2:3001');
    expect(problemsOf(() => parseServerConfig(['--public-address', 'wss://x.example'], {}))).toEqual([
      expect.stringContaining('--public-address (PUBLIC_ADDRESS)'),
    ]);
  });

  it('uses the documented defaults', () => {
    const config = parseServerConfig([], {});
    expect(config.port).toBe(3000);
    expect(config.host).toBe('127.0.0.1');
    expect(config.redisUrl).toBeNull();
    expect(config.room).toMatchObject({
      name: 'decla.red',
      playerLimit: 16,
      botCount: 16,
      scoreLimit: 1000,
      worldSize: 8000,
      patchRate: 20,
      reconnectSeconds: 20,
    });
    expect(Number.isInteger(config.room.seed)).toBe(true);
  });

  it('takes rooms up to 256 players and grows the default world with them (same density)', () => {
    const big = parseServerConfig(['--player-limit', '256', '--bot-count', '256'], {});
    expect(big.room.playerLimit).toBe(256);
    expect(big.room.worldSize).toBe(worldSizeFor(256));
    expect(worldSizeFor(256)).toBe(22627);
    expect(worldSizeFor(64)).toBe(11314);
    expect(worldSizeFor(8)).toBe(8000);
    // The area per character stays the default room's.
    expect(worldSizeFor(256) ** 2 / 256).toBeCloseTo(8000 ** 2 / 32, -3);
    // An explicit size always wins.
    expect(parseServerConfig(['--player-limit', '256', '--world-size', '9000'], {}).room.worldSize).toBe(
      9000,
    );
    expect(problemsOf(() => parseServerConfig(['--bot-count', '257'], {}))[0]).toMatch(/between 0 and 256/);
  });

  it('reads flags in both spellings and lets flags win over the environment', () => {
    const config = parseServerConfig(['--', '--port', '0', '--bot-count=3', '--name', 'Arena'], {
      PORT: '4000',
      BOT_COUNT: '9',
      SCORE_LIMIT: '50',
      SEED: '42',
      REDIS_URL: 'redis://127.0.0.1:6379',
    });
    expect(config.port).toBe(0);
    expect(config.room.botCount).toBe(3);
    expect(config.room.name).toBe('Arena');
    expect(config.room.scoreLimit).toBe(50);
    expect(config.room.seed).toBe(42);
    expect(config.redisUrl).toBe('redis://127.0.0.1:6379');
  });

  it('lists every bad value at once, naming the flag and the variable', () => {
    const problems = problemsOf(() =>
      parseServerConfig(['--player-limit', '0', '--patch-rate', 'fast'], { WORLD_SIZE: '-5', PORT: '70000' }),
    );
    expect(problems).toHaveLength(4);
    expect(problems.join('\n')).toContain('--player-limit (PLAYER_LIMIT) must be between 1 and 256 (got 0)');
    expect(problems.join('\n')).toContain('--patch-rate (PATCH_RATE) must be a number (got "fast")');
    expect(problems.join('\n')).toContain('--world-size (WORLD_SIZE) must be between 1000 and 50000');
    expect(problems.join('\n')).toContain('port must be between 0 and 65535');
  });

  it('rejects unknown flags, fractional counts and bad Redis URLs', () => {
    expect(problemsOf(() => parseServerConfig(['--bots', '3'], {}))[0]).toMatch(/Unknown option '--bots'/);
    expect(problemsOf(() => parseServerConfig(['--bot-count', '2.5'], {}))[0]).toMatch(/integer/);
    expect(problemsOf(() => parseServerConfig([], { REDIS_URL: 'localhost' }))[0]).toMatch(/redis:\/\//);
  });

  it('formats the error message with one line per problem', () => {
    const error = new ConfigError(['a is wrong', 'b is wrong']);
    expect(error.message).toBe('decla.red server: invalid configuration:\n  - a is wrong\n  - b is wrong');
    expect(usage()).toContain('--score-limit');
  });
});

describe('resolveRoomOptions', () => {
  it('validates options given by a host application', () => {
    expect(resolveRoomOptions({ botCount: 0, seed: 7 }, () => 0.5)).toMatchObject({ botCount: 0, seed: 7 });
    expect(resolveRoomOptions({}, () => 0.5).seed).toBe(Math.floor(0.5 * 0xffffffff));
    expect(problemsOf(() => resolveRoomOptions({ name: '' }))[0]).toMatch(/name must be a string of 1–40/);
    expect(problemsOf(() => resolveRoomOptions({ scoreLimit: Number.NaN }))[0]).toMatch(/finite number/);
  });
});
