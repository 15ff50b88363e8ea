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
