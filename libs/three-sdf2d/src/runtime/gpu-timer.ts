/** The constants of EXT_disjoint_timer_query_webgl2 (not in lib.dom). */
interface TimerQueryExtension {
  readonly TIME_ELAPSED_EXT: number;
  readonly GPU_DISJOINT_EXT: number;
}

/**
 * GPU time of a sequence of sections (e.g. the distance and the lighting pass) with
 * EXT_disjoint_timer_query_webgl2. Queries are read back frames later without stalling; results
 * of frames during which the GPU was disjoint (clock change, context switch) are dropped.
 * `available` is false where the extension is missing (most software renderers, many browsers
 * that hide it for privacy); then every reading is null.
 */
export class GpuTimer {
  readonly available: boolean;
  private readonly ext: TimerQueryExtension | null;
  private readonly pending: Array<{ section: number; query: WebGLQuery }> = [];
  private readonly free: WebGLQuery[] = [];
  private readonly smoothed: Array<number | null>;
  private active = -1;

  constructor(
    private readonly gl: WebGL2RenderingContext,
    readonly sections: number,
    /** Weight of a new reading in the running average. */
    private readonly smoothing = 0.2,
  ) {
    this.ext = gl.getExtension('EXT_disjoint_timer_query_webgl2') as TimerQueryExtension | null;
    this.available = this.ext !== null;
    this.smoothed = Array.from({ length: sections }, () => null);
  }

  /** Starts timing `section`, ending the previous one (only one query may run at a time). */
  begin(section: number): void {
    if (!this.ext || this.gl.isContextLost()) return;
    this.end();
    const query = this.free.pop() ?? this.gl.createQuery();
    if (!query) return;
    this.gl.beginQuery(this.ext.TIME_ELAPSED_EXT, query);
    this.pending.push({ section, query });
    this.active = section;
  }

  /** Ends the running section, if any. */
  end(): void {
    if (!this.ext || this.active < 0) return;
    this.gl.endQuery(this.ext.TIME_ELAPSED_EXT);
    this.active = -1;
  }

  /** Collects finished queries; call once per frame. */
  poll(): void {
    if (!this.ext || this.gl.isContextLost()) return;
    const disjoint = this.gl.getParameter(this.ext.GPU_DISJOINT_EXT) as boolean;
    while (this.pending.length > 0) {
      const first = this.pending[0];
      if (!first || first.section === this.active) break;
      if (!this.gl.getQueryParameter(first.query, this.gl.QUERY_RESULT_AVAILABLE)) break;
      this.pending.shift();
      const ns = this.gl.getQueryParameter(first.query, this.gl.QUERY_RESULT) as number;
      this.free.push(first.query);
      if (disjoint) continue;
      const ms = ns / 1e6;
      const previous = this.smoothed[first.section];
      this.smoothed[first.section] =
        previous === null || previous === undefined ? ms : previous + this.smoothing * (ms - previous);
    }
  }

  /** Smoothed GPU milliseconds of `section`, or null when unavailable or not measured yet. */
  milliseconds(section: number): number | null {
    return this.smoothed[section] ?? null;
  }

  /** Forgets the queries (after a context restore they belong to a dead context). */
  reset(): void {
    this.pending.length = 0;
    this.free.length = 0;
    this.active = -1;
    this.smoothed.fill(null);
  }

  dispose(): void {
    if (!this.gl.isContextLost()) {
      this.end();
      for (const q of [...this.free, ...this.pending.map((p) => p.query)]) this.gl.deleteQuery(q);
    }
    this.reset();
  }
}
