import { mkdtempSync, writeFileSync } from 'node:fs';
import type { IncomingMessage } from 'node:http';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { DEFAULT_OPS_CONFIG } from '../src/config/ops-config.js';
import { parseServerConfig, usage } from '../src/config/server-config.js';
import { budgetKey, clientAddress } from '../src/net/client-address.js';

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

  it('reads flags and environment, flags first, with --trust-proxy as hops or CIDR list', () => {
    const config = parseServerConfig(
      ['--max-rooms', '4', '--trust-proxy', '1', '--log-level=debug', '--drain-seconds', '2.5'],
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
      trustProxy: 1,
      logLevel: 'debug',
      drainSeconds: 2.5,
      maxStreams: 3,
      metricsToken: 'sixteen-chars-ok',
      logFormat: 'pretty',
    });
    expect(parseServerConfig([], { TRUST_PROXY: 'false' }).ops.trustProxy).toBe(0);
    expect(parseServerConfig(['--trust-proxy', '10.0.0.0/8, 127.0.0.1'], {}).ops.trustProxy).toEqual([
      '10.0.0.0/8',
      '127.0.0.1',
    ]);
    // "true" would trust every hop, i.e. the part of the header the client writes.
    expect(() => parseServerConfig(['--trust-proxy', 'true'], {})).toThrow(/hop count/);
    expect(() => parseServerConfig(['--trust-proxy', '10.0.0.0/99'], {})).toThrow(/--trust-proxy/);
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

  it('takes the right-most untrusted X-Forwarded-For hop; a forged first hop changes nothing', () => {
    const req = (xff: string, peer = '::ffff:127.0.0.1') =>
      ({
        headers: { 'x-forwarded-for': xff },
        socket: { remoteAddress: peer },
      }) as unknown as IncomingMessage;
    // The client wrote "6.6.6.6", nginx appended the real peer 203.0.113.7.
    const forged = req('6.6.6.6, 203.0.113.7');
    expect(clientAddress(forged, 0)).toBe('127.0.0.1');
    expect(clientAddress(forged, 1)).toBe('203.0.113.7');
    expect(clientAddress(forged, ['127.0.0.1'])).toBe('203.0.113.7');
    expect(clientAddress(forged, ['10.0.0.0/8'])).toBe('127.0.0.1');
    // Two proxies: a load balancer at 10.1.2.3 in front of nginx on loopback.
    const twice = req('6.6.6.6, 198.51.100.9, 10.1.2.3');
    expect(clientAddress(twice, 2)).toBe('198.51.100.9');
    expect(clientAddress(twice, ['10.0.0.0/8', '127.0.0.1'])).toBe('198.51.100.9');
    expect(clientAddress(req('', '10.0.0.5'), 1)).toBe('10.0.0.5');
  });

  it('counts IPv6 by /64 and IPv4 by address', () => {
    expect(budgetKey('2001:db8:1:2:aaaa::1')).toBe('2001:db8:1:2::/64');
    expect(budgetKey('2001:db8:1:2:ffff:ffff:ffff:ffff')).toBe('2001:db8:1:2::/64');
    expect(budgetKey('2001:db8::1')).toBe('2001:db8:0:0::/64');
    expect(budgetKey('2001:db8:1:3::1')).not.toBe(budgetKey('2001:db8:1:2::1'));
    expect(budgetKey('::1')).toBe('0:0:0:0::/64');
    expect(budgetKey('203.0.113.7')).toBe('203.0.113.7');
  });

  it('reads the metrics token from METRICS_TOKEN_FILE / --metrics-token-file (kept out of ps)', () => {
    const dir = mkdtempSync(join(tmpdir(), 'decla-token-'));
    const file = join(dir, 'token');
    writeFileSync(file, 'from-a-mounted-secret\n');
    expect(parseServerConfig([], { METRICS_TOKEN_FILE: file }).ops.metricsToken).toBe(
      'from-a-mounted-secret',
    );
    expect(
      parseServerConfig(['--metrics-token-file', file], { METRICS_TOKEN: 'from-the-environment' }).ops
        .metricsToken,
    ).toBe('from-a-mounted-secret');
    expect(() => parseServerConfig(['--metrics-token-file', join(dir, 'missing')], {})).toThrow(
      /--metrics-token-file \(METRICS_TOKEN_FILE\) cannot be read/,
    );
    writeFileSync(file, 'short');
    expect(() => parseServerConfig([], { METRICS_TOKEN_FILE: file })).toThrow(/--metrics-token/);
  });
});
