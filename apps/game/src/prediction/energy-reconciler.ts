/**
 * Predicted energy, reconciled like the body: the server's energy (one round trip old) is compared
 * with the prediction of that moment, from a short history, and a share of the difference is fed back.
 */
export class EnergyReconciler {
  private readonly history: { at: number; value: number }[] = [];

  /** Records `predicted` at `now`; returns 30 % of the error against `server`, to add to ours. */
  correction(now: number, predicted: number, server: number, rttMs: number): number {
    const h = this.history;
    h.push({ at: now, value: predicted });
    while (h.length > 2 && (h[0] as { at: number }).at < now - 2000) h.shift();
    const then = now - rttMs;
    let past = predicted;
    for (const e of h) if (e.at <= then) past = e.value;
    return (server - past) * 0.3;
  }
}
