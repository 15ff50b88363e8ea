import type { IncomingMessage } from 'node:http';
import { describe, expect, it } from 'vitest';
import { DEFAULT_OPS_CONFIG } from '../src/config/ops-config.js';
import { parseServerConfig, usage } from '../src/config/server-config.js';
import { clientAddress } from '../src/http/socket-limit.js';

describe('operating flags', () => {
  it('defaults to the limits of a small public server', () => {
    expect(parseServerConfig([], {}).ops).toEqual(DEFAULT_OPS_CONFIG);
    expect(DEFAULT_OPS_CONFIG).toMatchObject({
      drainSeconds: 10,
      maxRooms: 16,
      maxPrivateRooms: 8,
      maxSocketsPerIp: 8,
    });
    expect(() => parseServerConfig(['--max-private-rooms=300'], {})).toThrow(
      /--max-private-rooms \(MAX_PRIVATE_ROOMS\) must be between 0 and 256/,
    );
    expect(usage()).toMatch(/--max-sockets-per-ip\s+MAX_SOCKETS_PER_IP/);
  });

  it('reads flags and environment, flags first, with --trust-proxy as a switch', () => {
    const config = parseServerConfig(
      ['--max-rooms', '4', '--trust-proxy', '--log-level=debug', '--drain-seconds', '2.5'],
      {
        MAX_ROOMS: '9',
        MAX_PRIVATE_ROOMS: '0',
        MAX_STREAMS: '3',
        METRICS_TOKEN: 'sixteen-chars-ok',
        LOG_FORMAT: 'pretty',
      },
    );
    expect(config.ops).toMatchObject({
      maxRooms: 4,
      maxPrivateRooms: 0,
      trustProxy: true,
      logLevel: 'debug',
      drainSeconds: 2.5,
      maxStreams: 3,
      metricsToken: 'sixteen-chars-ok',
      logFormat: 'pretty',
    });
    expect(parseServerConfig([], { TRUST_PROXY: 'false' }).ops.trustProxy).toBe(false);
  });

  it('lists every bad operating value at once', () => {
    expect(() =>
      parseServerConfig(
        ['--max-rooms', '0', '--log-level', 'loud', '--metrics-token', 'short', '--rooms', '5'],
        { MAX_SOCKETS_PER_IP: 'many', TRUST_PROXY: 'maybe', MAX_ROOMS: '2' },
      ),
    ).toThrow(
      /--log-level \(LOG_LEVEL\) must be one of[\s\S]*--max-rooms \(MAX_ROOMS\) must be between 1 and 256[\s\S]*--max-sockets-per-ip \(MAX_SOCKETS_PER_IP\) must be a finite number \(got "many"\)[\s\S]*--trust-proxy[\s\S]*--metrics-token/,
    );
    expect(() => parseServerConfig(['--rooms', '5', '--max-rooms', '4'], {})).toThrow(
      /cannot exceed --max-rooms/,
    );
  });

  it('takes the client address from the socket, or X-Forwarded-For only when trusted', () => {
    const req = {
      headers: { 'x-forwarded-for': '203.0.113.7, 10.0.0.1' },
      socket: { remoteAddress: '::ffff:127.0.0.1' },
    } as unknown as IncomingMessage;
    expect(clientAddress(req, false)).toBe('127.0.0.1');
    expect(clientAddress(req, true)).toBe('203.0.113.7');
  });
});
