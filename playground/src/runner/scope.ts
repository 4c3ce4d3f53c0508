/**
 * Per-program cleanup: timers, animation frames and window/document listeners a program registers
 * are recorded in the scope that is current at registration (the program being built, or the
 * live one), and removed when that program is replaced, so a swapped-out program leaves nothing
 * running. The runner's own timers use the `native` functions, which are never recorded.
 * @module
 */

/** The browser's functions, captured before patching. */
export const native = {
  setTimeout: window.setTimeout.bind(window),
  clearTimeout: window.clearTimeout.bind(window),
  setInterval: window.setInterval.bind(window),
  clearInterval: window.clearInterval.bind(window),
  requestAnimationFrame: window.requestAnimationFrame.bind(window),
  cancelAnimationFrame: window.cancelAnimationFrame.bind(window),
};

/** What one program registered. */
export class Scope {
  private readonly timeouts = new Set<number>();
  private readonly intervals = new Set<number>();
  private readonly frames = new Set<number>();
  private readonly listeners: { target: EventTarget; type: string; fn: EventListenerOrEventListenerObject; options: boolean | EventListenerOptions | undefined }[] = [];

  /** Removes everything still registered. Idempotent. */
  dispose(): void {
    for (const id of this.timeouts) native.clearTimeout(id);
    for (const id of this.intervals) native.clearInterval(id);
    for (const id of this.frames) native.cancelAnimationFrame(id);
    for (const l of this.listeners) removeListener.call(l.target, l.type, l.fn, l.options);
    this.timeouts.clear();
    this.intervals.clear();
    this.frames.clear();
    this.listeners.length = 0;
  }

  /** @internal */ addTimeout(id: number): void {
    this.timeouts.add(id);
  }
  /** @internal */ dropTimeout(id: number): void {
    this.timeouts.delete(id);
  }
  /** @internal */ addInterval(id: number): void {
    this.intervals.add(id);
  }
  /** @internal */ dropInterval(id: number): void {
    this.intervals.delete(id);
  }
  /** @internal */ addFrame(id: number): void {
    this.frames.add(id);
  }
  /** @internal */ dropFrame(id: number): void {
    this.frames.delete(id);
  }
  /** @internal */ addListener(target: EventTarget, type: string, fn: EventListenerOrEventListenerObject, options: boolean | AddEventListenerOptions | undefined): void {
    this.listeners.push({ target, type, fn, options });
  }
}

let current: Scope | null = null;

/** Makes `scope` the one new registrations go to (`null`: none are recorded). */
export function setCurrentScope(scope: Scope | null): void {
  current = scope;
}

/** The scope new registrations go to now. */
export function currentScope(): Scope | null {
  return current;
}

/** Runs `fn` with `scope` current, restoring the previous one after. */
export function withScope<T>(scope: Scope, fn: () => T): T {
  const prev = current;
  current = scope;
  try {
    return fn();
  } finally {
    current = prev;
  }
}

const addListener = EventTarget.prototype.addEventListener;
const removeListener = EventTarget.prototype.removeEventListener;

/** Patches the globals once; afterwards registrations go to the current scope. */
export function installScopes(): void {
  const w = window as unknown as Record<string, unknown>;
  w['setTimeout'] = (handler: TimerHandler, ms?: number, ...args: unknown[]): number => {
    const scope = current;
    if (typeof handler !== 'function') {
      const id = native.setTimeout(handler, ms, ...args);
      scope?.addTimeout(id);
      return id;
    }
    const id: number = native.setTimeout(
      (...a: unknown[]) => {
        scope?.dropTimeout(id);
        (handler as (...x: unknown[]) => void)(...a);
      },
      ms,
      ...args,
    );
    scope?.addTimeout(id);
    return id;
  };
  w['clearTimeout'] = (id?: number): void => {
    if (id !== undefined) current?.dropTimeout(id);
    native.clearTimeout(id);
  };
  w['setInterval'] = (handler: TimerHandler, ms?: number, ...args: unknown[]): number => {
    const id = native.setInterval(handler, ms, ...args);
    current?.addInterval(id);
    return id;
  };
  w['clearInterval'] = (id?: number): void => {
    if (id !== undefined) current?.dropInterval(id);
    native.clearInterval(id);
  };
  w['requestAnimationFrame'] = (fn: FrameRequestCallback): number => {
    const scope = current;
    const id = native.requestAnimationFrame((t) => {
      scope?.dropFrame(id);
      // Frames requested from this callback belong to the same program.
      const prev = current;
      current = scope;
      try {
        fn(t);
      } finally {
        current = prev;
      }
    });
    scope?.addFrame(id);
    return id;
  };
  w['cancelAnimationFrame'] = (id: number): void => {
    current?.dropFrame(id);
    native.cancelAnimationFrame(id);
  };
  for (const target of [window, document] as EventTarget[]) {
    (target as unknown as { addEventListener: EventTarget['addEventListener'] }).addEventListener = function (
      this: EventTarget,
      type: string,
      fn: EventListenerOrEventListenerObject | null,
      options?: boolean | AddEventListenerOptions,
    ): void {
      addListener.call(this, type, fn, options);
      if (fn) current?.addListener(this, type, fn, options);
    };
  }
}
