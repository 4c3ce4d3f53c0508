/**
 * The editor side of the runner: the sandboxed iframe, the typed postMessage channel and the
 * watchdog. Every command must be acknowledged within {@link WATCHDOG_MS} and the runner sends a
 * heartbeat twice a second; when either stops, the iframe is torn down and a new one is started
 * with the last good program at its frame.
 * @module
 */
import { TAG, isProtocolMessage, type Command, type FromRunner, type LoadCommand } from '../shared/protocol.js';

/** How long a command may wait for its acknowledgement. */
export const WATCHDOG_MS = 2000;
/** How long a new runner may take to say hello (a cold dev server compiles its modules first). */
export const HELLO_TIMEOUT_MS = 20_000;

/** Callbacks of a {@link RunnerHost}. */
export interface RunnerHostEvents {
  /** Every runner message (after the host's own bookkeeping). */
  message(msg: FromRunner): void;
  /** The runner hung and was restarted; `pending` is the load that was in flight, if any. */
  restarted(pending: LoadCommand | null): void;
}

/** The runner iframe and its channel. */
export class RunnerHost {
  private iframe: HTMLIFrameElement | null = null;
  private ready = false;
  private queue: Command[] = [];
  private seq = 0;
  private pending = new Map<number, { sentAt: number; command: Command }>();
  private lastBeat = 0;
  private lastGood: LoadCommand | null = null;
  private inFlight: LoadCommand | null = null;
  /** Latest known frame and play state, for restarts. */
  private frame = 0;
  private loadId = 0;
  /** Times restarted (for the UI and tests). */
  restarts = 0;
  /** Whether any runner ever said hello. */
  private everReady = false;
  /** Load the runner from the editor's own site (the isolated site did not load). */
  private sameSite = false;

  constructor(
    private readonly container: HTMLElement,
    /**
     * The runner page's URL for the n-th runner started (a fresh site per restart isolates hangs);
     * `sameSite` asks for the plain same-site URL (used when the other site never answered).
     */
    private readonly url: (n: number, sameSite: boolean) => string,
    private readonly events: RunnerHostEvents,
  ) {
    window.addEventListener('message', (e: MessageEvent<unknown>) => this.onMessage(e));
    document.addEventListener('visibilitychange', () => {
      // Timers in a hidden tab are throttled: do not mistake that for a hang.
      this.lastBeat = performance.now();
      for (const p of this.pending.values()) p.sentAt = performance.now();
    });
    setInterval(() => this.watch(), 250);
    this.start();
  }

  /** The iframe element. */
  get element(): HTMLIFrameElement | null {
    return this.iframe;
  }

  /** Sends a command (queued until the runner said hello). */
  send(command: Command): void {
    if (!this.ready) {
      // Only the newest load matters; transport commands before hello are replayed in order.
      if (command.type === 'load') this.queue = this.queue.filter((c) => c.type !== 'load');
      this.queue.push(command);
      return;
    }
    const seq = ++this.seq;
    this.pending.set(seq, { sentAt: performance.now(), command });
    if (command.type === 'load') this.inFlight = command;
    this.iframe?.contentWindow?.postMessage({ ...command, kinema: TAG, seq }, '*');
  }

  /** Loads a program; returns its id. */
  load(source: string, options: { frame: number; playing: boolean; speed: number; repeat: boolean }): number {
    const id = ++this.loadId;
    this.send({ type: 'load', id, source, ...options });
    return id;
  }

  /** Notes the current frame (from state reports), for restarts. */
  noteFrame(frame: number): void {
    this.frame = frame;
  }

  private start(): void {
    this.iframe?.remove();
    this.ready = false;
    this.pending.clear();
    const iframe = document.createElement('iframe');
    // allow-scripts without allow-same-origin: the program gets an opaque origin, so it cannot
    // reach the editor's DOM, cookies or localStorage.
    iframe.setAttribute('sandbox', 'allow-scripts');
    iframe.setAttribute('data-testid', 'runner');
    iframe.setAttribute('title', 'Program output');
    iframe.width = '640';
    iframe.height = '400';
    iframe.src = this.url(this.restarts, this.sameSite);
    this.iframe = iframe;
    this.lastBeat = performance.now();
    this.container.append(iframe);
  }

  private onMessage(e: MessageEvent<unknown>): void {
    if (!this.iframe || e.source !== this.iframe.contentWindow || !isProtocolMessage(e.data)) return;
    const msg = e.data as FromRunner;
    this.lastBeat = performance.now();
    switch (msg.type) {
      case 'hello': {
        this.ready = true;
        this.everReady = true;
        const queued = this.queue;
        this.queue = [];
        for (const c of queued) this.send(c);
        break;
      }
      case 'ack':
        this.pending.delete(msg.seq);
        break;
      case 'loaded':
        if (this.inFlight?.id === msg.id) {
          if (msg.ok) this.lastGood = this.inFlight;
          this.inFlight = null;
        }
        break;
      case 'state':
        this.frame = msg.state.frame;
        break;
    }
    this.events.message(msg);
  }

  private watch(): void {
    if (document.hidden || !this.iframe) return;
    const now = performance.now();
    let hung = this.ready && now - this.lastBeat > WATCHDOG_MS + 500;
    for (const p of this.pending.values()) if (now - p.sentAt > WATCHDOG_MS) hung = true;
    // A runner that never says hello (a crash while starting, or a host name the browser does not
    // resolve) counts as hung too; if none ever did, fall back to the editor's own site.
    if (!this.ready && now - this.lastBeat > HELLO_TIMEOUT_MS) {
      hung = true;
      if (!this.everReady) this.sameSite = true;
    }
    if (!hung) return;
    const pendingLoad = this.inFlight;
    const neverStarted = !this.ready;
    this.inFlight = null;
    this.restarts++;
    // Commands queued for a runner that never started are still wanted by the next one.
    if (!neverStarted) this.queue = [];
    this.start();
    if (neverStarted) return;
    if (this.lastGood) {
      // The last good program, at its frame, paused (if it was what hung, it must not hang again at once).
      this.send({ ...this.lastGood, id: ++this.loadId, frame: this.frame, playing: false });
    }
    this.events.restarted(pendingLoad);
  }
}
