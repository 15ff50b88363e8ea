import { Counter, collectDefaultMetrics, Gauge, Histogram, Registry } from 'prom-client';

/**
 * Prometheus metrics of this process, in their own registry so a host application's default
 * registry stays untouched (merge them with `Registry.merge` if you want one endpoint).
 */
export class GameMetrics {
  readonly registry = new Registry();
  readonly rooms = new Gauge({
    name: 'decla_rooms',
    help: 'Game rooms hosted by this process',
    registers: [this.registry],
  });
  readonly clients = new Gauge({
    name: 'decla_clients',
    help: 'Connected game clients in this process',
    registers: [this.registry],
  });
  readonly bots = new Gauge({
    name: 'decla_bots',
    help: 'Bots playing in this process',
    registers: [this.registry],
  });
  readonly stepSeconds = new Histogram({
    name: 'decla_physics_step_seconds',
    help: 'Wall time of one fixed physics step',
    buckets: [0.00005, 0.0001, 0.00025, 0.0005, 0.001, 0.002, 0.004, 0.008, 0.016, 0.05],
    registers: [this.registry],
  });
  readonly stepsBehind = new Counter({
    name: 'decla_physics_steps_dropped_total',
    help: 'Physics steps the accumulator dropped because the room fell behind',
    registers: [this.registry],
  });
  readonly sentBytes = new Counter({
    name: 'decla_sent_bytes_total',
    help: 'Bytes sent to game clients, by kind (patch = state and state patches, message = the rest)',
    labelNames: ['kind'] as const,
    registers: [this.registry],
  });
  readonly rejectedMessages = new Counter({
    name: 'decla_rejected_messages_total',
    help: 'Invalid client messages (failed schema or unknown type); each is a strike',
    labelNames: ['reason'] as const,
    registers: [this.registry],
  });
  readonly throttledMessages = new Counter({
    name: 'decla_throttled_messages_total',
    help: 'Valid client messages over their type budget, dropped without a strike (the newest is applied when the budget refills)',
    labelNames: ['type'] as const,
    registers: [this.registry],
  });
  readonly kickedClients = new Counter({
    name: 'decla_kicked_clients_total',
    help: 'Clients closed by the room (4002), by reason (strikes = too many invalid messages)',
    labelNames: ['reason'] as const,
    registers: [this.registry],
  });
  readonly rewindClamped = new Counter({
    name: 'decla_rewind_clamped_total',
    help: "Input frames (their shots rewind by the frame's view time) whose claimed view time lay outside the server's measured latency window; the estimate was used instead",
    registers: [this.registry],
  });
  readonly clientFps = new Histogram({
    name: 'decla_client_fps',
    help: 'Frame rates reported by game clients (clientStats every 15 s)',
    buckets: [5, 10, 15, 20, 25, 30, 40, 50, 60, 75, 90, 120, 144, 240],
    registers: [this.registry],
  });
  readonly clientDistanceScale = new Histogram({
    name: 'decla_client_distance_scale',
    help: 'Distance-pass render scale reported by game clients',
    buckets: [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1, 1.5, 2],
    registers: [this.registry],
  });
  readonly clientLightsScale = new Histogram({
    name: 'decla_client_lights_scale',
    help: 'Lights-pass render scale reported by game clients',
    buckets: [0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1, 1.5, 2],
    registers: [this.registry],
  });

  constructor(options: { defaultMetrics?: boolean } = {}) {
    if (options.defaultMetrics) collectDefaultMetrics({ register: this.registry, prefix: 'decla_' });
  }
}

let shared: GameMetrics | undefined;

/** The process-wide metrics every {@link GameRoom} reports into; created on first use. */
export function gameMetrics(): GameMetrics {
  shared ??= new GameMetrics({ defaultMetrics: true });
  return shared;
}
