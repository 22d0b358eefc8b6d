import { describe, expect, it } from 'vitest';
import { Client, WorkerError, type Port } from './client';
import type { Request } from './protocol';

/** A worker stand-in: records requests, lets the test answer them or fail. */
class FakePort implements Port {
  readonly sent: Request[] = [];
  private readonly listeners = new Map<string, ((event: never) => void)[]>();

  postMessage(message: Request): void {
    this.sent.push(message);
  }

  addEventListener(type: string, listener: (event: never) => void): void {
    this.listeners.set(type, [...(this.listeners.get(type) ?? []), listener]);
  }

  emit(type: string, event: object): void {
    for (const l of this.listeners.get(type) ?? []) l(event as never);
  }

  reply(data: unknown): void {
    this.emit('message', { data });
  }
}

const examples = { examples: [{ name: 'a', description: 'A' }], side: 400 };

describe('Client', () => {
  it('sends requests with distinct ids and matches replies out of order', async () => {
    const port = new FakePort();
    const client = new Client(port);
    const first = client.call('examples', {});
    const second = client.call('examples', {});
    const [r0, r1] = port.sent;
    expect(r0?.id).not.toBe(r1?.id);
    port.reply({ id: r1?.id, kind: 'examples', ...examples, side: 2 });
    port.reply({ id: r0?.id, kind: 'examples', ...examples, side: 1 });
    expect((await first).side).toBe(1);
    expect((await second).side).toBe(2);
    expect(client.inFlight).toBe(0);
  });

  it('passes the arguments through', () => {
    const port = new FakePort();
    void new Client(port).call('drawExample', {
      name: 'a',
      width: 3,
      height: 4,
      colors: [[1, 2, 3, 4]],
    });
    expect(port.sent[0]).toMatchObject({
      kind: 'drawExample',
      name: 'a',
      width: 3,
      height: 4,
      colors: [[1, 2, 3, 4]],
    });
  });

  it('rejects with the core message of an error reply', async () => {
    const port = new FakePort();
    const pending = new Client(port).call('examples', {});
    port.reply({ id: port.sent[0]?.id, kind: 'error', message: 'no such pair (choose another)' });
    await expect(pending).rejects.toThrow(new WorkerError('no such pair (choose another)'));
  });

  it('rejects a reply of the wrong kind', async () => {
    const port = new FakePort();
    const pending = new Client(port).call('examples', {});
    port.reply({
      id: port.sent[0]?.id,
      kind: 'drawExample',
      picture: { width: 1, height: 1, rgba: new Uint8ClampedArray(4) },
    });
    await expect(pending).rejects.toThrow(/asked for examples/);
  });

  it('fails every pending and later request when the worker dies', async () => {
    const port = new FakePort();
    const client = new Client(port);
    const a = client.call('examples', {});
    const b = client.call('examples', {});
    port.emit('error', { message: 'out of memory' });
    await expect(a).rejects.toThrow(/out of memory/);
    await expect(b).rejects.toThrow(/out of memory/);
    await expect(client.call('examples', {})).rejects.toThrow(/out of memory/);
    expect(port.sent).toHaveLength(2);
  });

  it('fails on a message that is not a reply or answers nothing pending', async () => {
    const garbled = new FakePort();
    const a = new Client(garbled).call('examples', {});
    garbled.reply({ hello: 'world' });
    await expect(a).rejects.toThrow(/not a reply/);

    const stray = new FakePort();
    const b = new Client(stray).call('examples', {});
    stray.reply({ id: 99, kind: 'examples', ...examples });
    await expect(b).rejects.toThrow(/request 99/);
  });
});
