/**
 * The page's side of the worker protocol: one promise per request, settled by the reply of the
 * same id.
 */

import {
  isReply,
  type Calls,
  type Kind,
  type ProgressReply,
  type Reply,
  type Request,
  type Result,
} from './protocol';

/** What the client needs of a worker (a `Worker`, or a fake in tests). */
export interface Port {
  postMessage(message: Request): void;
  addEventListener(type: 'message', listener: (event: MessageEvent<unknown>) => void): void;
  addEventListener(type: 'error', listener: (event: ErrorEvent) => void): void;
  addEventListener(type: 'messageerror', listener: (event: MessageEvent<unknown>) => void): void;
}

/** A failure reported by the worker, or of the worker itself. */
export class WorkerError extends Error {
  override readonly name = 'WorkerError';
}

interface Pending {
  resolve(reply: Reply): void;
  reject(error: Error): void;
  progress?: ((p: ProgressReply) => void) | undefined;
}

/** Reports of a long request's progress. */
export type OnProgress = (p: ProgressReply) => void;

export class Client {
  private nextId = 0;
  private readonly pending = new Map<number, Pending>();
  private broken: WorkerError | null = null;

  constructor(private readonly port: Port) {
    port.addEventListener('message', (event) => this.receive(event.data));
    port.addEventListener('error', (event) =>
      this.fail(new WorkerError(`the worker stopped: ${event.message || 'unknown error'}`)),
    );
    port.addEventListener('messageerror', () =>
      this.fail(new WorkerError('a reply from the worker could not be read')),
    );
  }

  /** Sends a request of kind `kind` and resolves with its result. */
  call<K extends Kind>(kind: K, args: Calls[K]['args'], progress?: OnProgress): Promise<Result<K>> {
    if (this.broken) return Promise.reject(this.broken);
    const id = this.nextId++;
    const request = { id, kind, ...args } as Request<K>;
    return new Promise<Result<K>>((resolve, reject) => {
      this.pending.set(id, {
        resolve: (reply) => {
          if (reply.kind === 'error') reject(new WorkerError(reply.message));
          else if (reply.kind === kind) resolve(reply as Result<K>);
          else reject(new WorkerError(`asked for ${kind} but the worker answered ${reply.kind}`));
        },
        reject,
        progress,
      });
      this.port.postMessage(request);
    });
  }

  /** Requests still waiting for their reply. */
  get inFlight(): number {
    return this.pending.size;
  }

  private receive(data: unknown): void {
    if (!isReply(data)) {
      this.fail(new WorkerError('the worker sent a message that is not a reply'));
      return;
    }
    const waiting = this.pending.get(data.id);
    if (!waiting) {
      this.fail(new WorkerError(`the worker answered request ${data.id}, which was not waiting`));
      return;
    }
    if (data.kind === 'progress') {
      waiting.progress?.(data);
      return;
    }
    this.pending.delete(data.id);
    waiting.resolve(data);
  }

  /** Rejects every pending request with `error`, as when the worker is stopped on purpose. */
  abandon(error: WorkerError): void {
    this.fail(error);
  }

  /** Rejects every pending request and every later one: the worker cannot be trusted anymore. */
  private fail(error: WorkerError): void {
    this.broken = error;
    for (const waiting of this.pending.values()) waiting.reject(error);
    this.pending.clear();
  }
}
