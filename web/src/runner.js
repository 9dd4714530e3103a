// The page's side of the worker: requests as promises, progress forwarded, and stopping.
//
// A run inside wasm cannot be interrupted, so stopping terminates the worker. To make that
// (and superseding a stale run after an edit) instant, a spare worker with its module already
// instantiated waits beside the active one and takes over.
//
// A fresh module is slow: the browser first compiles wasm with its baseline compiler and
// optimises a function only once it has run hot, so the first F/A-18 run in a worker takes
// about four times as long as the next. The spare therefore runs a few warm-up requests
// (setWarmup: the page passes an F/A-18 figure deck) while nobody waits for it, and takes the
// active worker's place as soon as that is idle; the old active worker is warmed as the spare.

export class Stopped extends Error {
  constructor() {
    super('stopped');
    this.stopped = true;
  }
}

class Slot {
  constructor(url, onMessage) {
    this.worker = new Worker(url);
    this.pending = new Map();
    this.ready = new Promise((resolve, reject) => {
      this.worker.onmessage = ({ data }) => {
        if (data.type === 'ready') resolve(data.ms);
        else if (data.type === 'fatal') reject(new Error(data.error));
        else onMessage(this, data);
      };
      this.worker.onerror = (e) => {
        e.preventDefault();
        reject(new Error(e.message || 'the worker failed to start'));
      };
    });
    this.ready.catch(() => {});
    this.warm = false;
  }

  terminate() {
    this.worker.terminate();
    for (const p of this.pending.values()) p.reject(new Stopped());
    this.pending.clear();
  }
}

export class Runner {
  constructor(url, { onProgress = () => {} } = {}) {
    this.url = url;
    this.onProgress = onProgress;
    this.nextId = 1;
    this.lastAnswer = 0;
    this.warmup = new Promise((resolve) => { this.setWarmup = resolve; });
    this.active = this.spawn();
    this.spare = null;
    this.keepSpare();
  }

  // Runs the warm-up requests in the spare, then lets it take over from a cold, idle active
  // worker.
  async warmSpare(slot) {
    const requests = await this.warmup;
    try {
      await slot.ready;
      for (const { op, req } of requests) {
        await this.activeIdle(); // on two cores, a warm-up beside a user's run slows that run
        if (this.spare !== slot) return; // it took over after a stop: it serves the user now
        await this.send(slot, op, req);
      }
    } catch {
      return; // terminated meanwhile, or a failing warm-up: nothing is lost
    }
    slot.warm = true;
    this.promoteWhenIdle();
  }

  // Resolves once the active worker has had nothing to do for IDLE_MS.
  async activeIdle() {
    const IDLE_MS = 300;
    while (this.active.pending.size > 0 || performance.now() - this.lastAnswer < IDLE_MS) {
      await new Promise((r) => setTimeout(r, 100));
    }
  }

  promoteWhenIdle() {
    const spare = this.spare;
    if (!spare || !spare.warm || this.active.warm) return;
    if (this.active.pending.size > 0) {
      setTimeout(() => this.promoteWhenIdle(), 100);
      return;
    }
    this.spare = this.active;
    this.active = spare;
    this.warmSpare(this.spare);
  }

  // True once the active worker has run the warm-up (the browser test waits for it).
  get warm() {
    return this.active.warm;
  }

  spawn() {
    return new Slot(this.url, (slot, msg) => this.onMessage(slot, msg));
  }

  // The spare is started once the active worker is up, so the two do not compete for the CPU
  // while the page loads.
  keepSpare() {
    const active = this.active;
    active.ready.then(() => {
      if (this.active === active && !this.spare) {
        this.spare = this.spawn();
        this.warmSpare(this.spare);
      }
    }, () => {});
  }

  get ready() {
    return this.active.ready;
  }

  onMessage(slot, msg) {
    const p = slot.pending.get(msg.id);
    if (!p) return;
    if (msg.type === 'progress') {
      this.onProgress(msg.time, msg.fintim, msg.run);
    } else if (msg.type === 'result') {
      slot.pending.delete(msg.id);
      if (slot === this.active) this.lastAnswer = performance.now();
      if (msg.error) p.reject(new Error(msg.error));
      else p.resolve({ result: msg.result, ms: msg.ms });
    }
  }

  // -> Promise<{result, ms}>; rejects with Stopped if the worker is terminated first.
  request(op, req) {
    return this.send(this.active, op, req);
  }

  send(slot, op, req) {
    const id = this.nextId++;
    return new Promise((resolve, reject) => {
      slot.pending.set(id, { resolve, reject, op, since: performance.now() });
      slot.worker.postMessage({ id, op, req });
    });
  }

  // How long the oldest unanswered request has waited (0 if none).
  busyFor() {
    let since = Infinity;
    for (const p of this.active.pending.values()) since = Math.min(since, p.since);
    return since === Infinity ? 0 : performance.now() - since;
  }

  // Ends whatever the active worker is doing; its requests reject with Stopped.
  stop() {
    const old = this.active;
    this.active = this.spare || this.spawn();
    this.spare = null;
    old.terminate();
    this.keepSpare();
  }
}
