/**
 * How far back a shot may rewind its targets, decided by the server rather than by the claim in
 * the shot's input frame (`viewTick`). A claim is accepted only inside the window the server's own
 * latency measurement allows; a claim outside it is replaced by the server's estimate — not
 * rejected, so an honest player whose claim jittered out of the window still gets a fair rewind —
 * and the hard bound (`MAX_REWIND_MS`) holds either way. Counter-Strike closed the same hole by
 * checking the command's tick against the server's latency estimate instead of trusting it.
 */

/** What {@link acceptRewind} decided. */
export interface AcceptedRewind {
  /** The rewind the shot gets, ms, in [0, bound]. */
  ms: number;
  /** The claim lay outside [estimate − margin, estimate + margin] and was replaced. */
  outside: boolean;
}

/**
 * The rewind a shot gets. Pure.
 *
 * @param claimedMs - the view age the client claims (server tick − its `viewTick`, in ms)
 * @param estimateMs - the view age the server expects for that client (measured RTT + the client's
 *   interpolation delay)
 * @param marginMs - how far an honest claim may stray from the estimate (jitter)
 * @param boundMs - the longest rewind at all (`MAX_REWIND_MS`)
 * @example
 * ```ts
 * acceptRewind(250, 110, 50, 250); // { ms: 110, outside: true }: a 0 ms client claiming the bound
 * acceptRewind(230, 250, 120, 250); // { ms: 230, outside: false }
 * ```
 */
export function acceptRewind(
  claimedMs: number,
  estimateMs: number,
  marginMs: number,
  boundMs: number,
): AcceptedRewind {
  const bound = Math.max(0, boundMs);
  const estimate = Math.min(bound, Math.max(0, Number.isFinite(estimateMs) ? estimateMs : 0));
  const margin = Math.max(0, Number.isFinite(marginMs) ? marginMs : 0);
  if (!Number.isFinite(claimedMs)) return { ms: estimate, outside: true };
  const inside = claimedMs >= estimateMs - margin && claimedMs <= estimateMs + margin;
  if (!inside) return { ms: estimate, outside: true };
  return { ms: Math.min(bound, Math.max(0, claimedMs)), outside: false };
}

/**
 * The view ages the server expects of one player's shots, set by the room from its own latency
 * measurement (`Simulation.setRewindWindow`). Without one, a claim is only bounded by
 * `maxRewindMs`.
 */
export interface RewindWindow {
  /** The view age the server expects, ms (measured RTT + the client's interpolation delay). */
  expectedMs: number;
  /** How far an honest claim may stray from it, ms. */
  marginMs: number;
}
