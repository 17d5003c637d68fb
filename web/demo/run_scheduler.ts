// When the demo meshes: a new request cancels a stale run, and while a vertex is
// dragged (a "live" request) a run in progress is left to finish, and the latest
// request runs after it, unless the run takes much longer than the last one did.
// The scheduling only: what a run does is the caller's `run`.

/** While dragging, a run in progress is left to finish unless it takes this much longer than the last one. */
export const LIVE_PATIENCE = 3;

export interface RunSchedulerHooks {
  /** One run; it must stop soon after `signal` aborts (a newer request superseded it). */
  run(signal: AbortSignal): Promise<void>;
  /** A run in progress was cancelled by a newer request. */
  cancelled(): void;
  /** The current run ended; `another` when a live request waits and starts now. */
  settled(another: boolean): void;
}

export class RunScheduler {
  private controller: AbortController | undefined;
  private started = 0;
  private lastRunMs = 300;
  private pendingLive = false;
  private readonly hooks: RunSchedulerHooks;

  constructor(hooks: RunSchedulerHooks) {
    this.hooks = hooks;
  }

  /** A run is in progress. */
  get running(): boolean {
    return this.controller !== undefined;
  }

  /** Milliseconds the last completed run took (for the status line). */
  get lastMs(): number {
    return this.lastRunMs;
  }

  /** Mesh again now, or (live, while a recent run is in progress) once it ends. */
  request(opts: { live?: boolean } = {}): void {
    if (this.controller) {
      const age = performance.now() - this.started;
      if (opts.live && age < Math.max(400, LIVE_PATIENCE * this.lastRunMs)) {
        this.pendingLive = true;
        return;
      }
      this.controller.abort();
      this.hooks.cancelled();
    }
    this.start();
  }

  /** A run that completed calls this with its own signal: it sets the patience of live requests. */
  completed(signal: AbortSignal): void {
    if (this.controller?.signal === signal) this.lastRunMs = performance.now() - this.started;
  }

  private start(): void {
    const my = new AbortController();
    this.controller = my;
    this.pendingLive = false;
    this.started = performance.now();
    void this.hooks.run(my.signal).finally(() => {
      if (this.controller !== my) return;
      this.controller = undefined;
      const another = this.pendingLive;
      this.hooks.settled(another);
      if (another) this.start();
    });
  }
}
