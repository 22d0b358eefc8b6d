/**
 * The page's handle on the physics core: a worker behind a [`Client`], restarted when a long
 * computation is cancelled (a busy worker reads no messages, so stopping it is the way to
 * cancel at once, whatever it is doing).
 */

import { Client, WorkerError, type OnProgress } from './client';
import type { Calls, Kind, Result } from './protocol';

/** A request abandoned because the reader cancelled it. */
export class CancelledError extends WorkerError {
  constructor() {
    super('cancelled');
  }
}

export interface Spawned {
  postMessage: Worker['postMessage'];
  addEventListener: Worker['addEventListener'];
  terminate(): void;
}

export class Core {
  private worker: Spawned;
  private client: Client;
  /** Called after a restart: whatever the worker held (the last morph) is gone. */
  onRestart: () => void = () => {};

  constructor(private readonly spawn: () => Spawned) {
    this.worker = spawn();
    this.client = new Client(this.worker);
  }

  call<K extends Kind>(kind: K, args: Calls[K]['args'], progress?: OnProgress): Promise<Result<K>> {
    return this.client.call(kind, args, progress);
  }

  /** Stops every pending request (they reject with [`CancelledError`]) and starts afresh. */
  cancel(): void {
    this.worker.terminate();
    this.client.abandon(new CancelledError());
    this.worker = this.spawn();
    this.client = new Client(this.worker);
    this.onRestart();
  }
}
