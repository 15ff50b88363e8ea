import { Agent, request } from 'node:http';

/** An answer read in full. */
export interface Answer {
  status: number;
  headers: Record<string, string | string[] | undefined>;
  body: string;
}

/** Keep-alive agents per local address, so a flood reuses its connections as a real one would. */
const agents = new Map<string, Agent>();

/**
 * POSTs JSON from a chosen local address (any 127.x.y.z is loopback on Linux), so one test can
 * play several client addresses against a server on 127.0.0.1.
 */
export function postFrom(
  url: string,
  path: string,
  body: object,
  localAddress: string,
  headers: Record<string, string> = {},
): Promise<Answer> {
  let agent = agents.get(localAddress);
  if (!agent) {
    agent = new Agent({ keepAlive: true, maxSockets: 64, localAddress });
    agents.set(localAddress, agent);
  }
  const payload = JSON.stringify(body);
  return new Promise((resolve, reject) => {
    const req = request(
      `${url}${path}`,
      {
        method: 'POST',
        agent,
        headers: {
          'content-type': 'application/json',
          'content-length': Buffer.byteLength(payload),
          ...headers,
        },
      },
      (res) => {
        let text = '';
        res.setEncoding('utf8');
        res.on('data', (chunk: string) => {
          text += chunk;
        });
        res.on('end', () => resolve({ status: res.statusCode ?? 0, headers: res.headers, body: text }));
        res.on('error', reject);
      },
    );
    req.on('error', reject);
    req.end(payload);
  });
}

/** Closes the pooled connections (after a test). */
export function closeAgents(): void {
  for (const agent of agents.values()) agent.destroy();
  agents.clear();
}

/** An upgrade attempt: accepted (the socket stays open until `close`) or refused with a status. */
export interface Upgrade {
  accepted: boolean;
  status: number;
  close(): void;
}

/** Opens a WebSocket (bare upgrade, no frames) to `path` from a chosen local address. */
export function upgradeFrom(
  url: string,
  path: string,
  localAddress: string,
  headers: Record<string, string> = {},
): Promise<Upgrade> {
  return new Promise((resolve, reject) => {
    const req = request(`${url}${path}`, {
      localAddress,
      headers: {
        connection: 'Upgrade',
        upgrade: 'websocket',
        'sec-websocket-version': '13',
        'sec-websocket-key': Buffer.from(Math.random().toString(36).slice(2, 18).padEnd(16, 'x')).toString(
          'base64',
        ),
        ...headers,
      },
    });
    req.on('upgrade', (res, socket) => {
      socket.on('error', () => {});
      resolve({ accepted: true, status: res.statusCode ?? 101, close: () => socket.destroy() });
    });
    req.on('response', (res) => {
      res.resume();
      resolve({ accepted: false, status: res.statusCode ?? 0, close: () => req.destroy() });
    });
    req.on('error', reject);
    req.end();
  });
}
