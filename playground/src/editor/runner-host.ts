/**
 * The editor side of the runner: the sandboxed iframe, its channel and the watchdog.
 *
 * **Channel.** When the runner page has loaded (before any program ran in it), the editor hands
 * it one end of a `MessageChannel`; every command and report travels over that port, and the
 * editor listens to no `window` message at all. Every report is checked by
 * {@link parseRunnerMessage} before anything reads it.
 *
 * **Navigation.** A program can navigate its own frame (`location.href = …`, a link, a reload).
 * The iframe's second `load` event shows it: that runner is abandoned at once (its port closed,
 * nothing more sent to it) and a fresh one is started, so the page the frame went to never
 * receives a command or a program.
 *
 * **Watchdog.** Every command must be acknowledged in time ({@link WATCHDOG_MS}) and the runner
 * sends a heartbeat twice a second. A load is built synchronously, so the runner reports each
 * step as it begins (`progress`): the steps that run program code get {@link BUILD_MS} each, the
 * runner's own (creating the WebGL context, compiling shaders) {@link RUNNER_STEP_MS}. A program
 * that prints or plots while it builds gives signs of life, each of which lets its step run on,
 * up to {@link SLOW_BUILD_MS} in all; a hang (a regex, an allocation bomb, an overridden loop
 * guard) gives none. When a limit passes, the iframe is torn down and a new one is started:
 * - a load that did not finish building is retried once with {@link SLOW_BUILD_MS} when nothing
 *   good was running yet (a slow first build is not mistaken for a hang), otherwise the last
 *   good program is restored, playing as it was;
 * - a hang of the live program restores it paused at its frame (playing, it would hang again).
 * Deadlines are moved on by the editor's own timer lag, so a machine too busy to run the editor's
 * timers on time is not taken for a hung runner.
 *
 * **Floods.** At most {@link MAX_MESSAGES_PER_SECOND} reports a second are read; more are dropped
 * unread, and a runner that sends more than {@link FLOOD_MESSAGES_PER_SECOND} in a second, or
 * breaks the schema {@link MAX_INVALID} times, is replaced like a hung one.
 * @module
 */
import { PROGRAM_STEPS, TAG, type Command, type FromRunner, type LoadCommand } from '../shared/protocol.js';
import { parseRunnerMessage, whyInvalid } from '../shared/validate.js';

/** How long a transport command may wait for its acknowledgement. */
export const WATCHDOG_MS = 2000;
/** How long a load may take to build and acknowledge, first try. */
export const BUILD_MS = 2000;
/** The build limit of a retried (or explicitly slow) load. */
export const SLOW_BUILD_MS = 10_000;
/** The limit of the runner's own heavy steps of a load (WebGL context, shader compilation). */
export const RUNNER_STEP_MS = 30_000;
/** How long a new runner may take to say hello (a cold dev server compiles its modules first). */
export const HELLO_TIMEOUT_MS = 20_000;
/**
 * A transport command may take this many times as long as the runner's recent slowest one (a
 * decaying maximum of the handling times it reports), within [{@link WATCHDOG_MS},
 * {@link SLOW_BUILD_MS}]; likewise the heartbeat's gap. A machine that got slow is told apart
 * from a runner that hung by the runner's own recent pace.
 */
export const PACE_FACTOR = 4;
/** Reports read per second; the rest are dropped unread. */
export const MAX_MESSAGES_PER_SECOND = 400;
/** Reports per second past which the runner counts as flooding the editor and is replaced. */
export const FLOOD_MESSAGES_PER_SECOND = 4000;
/** Malformed reports a runner may send before it is replaced. */
export const MAX_INVALID = 50;
/** The loop guard's limit inside a build with {@link SLOW_BUILD_MS} (normally 1 s). */
export const SLOW_LOOP_LIMIT_MS = 8000;

const WATCH_INTERVAL_MS = 250;

/** Why a runner was replaced. */
export type RestartReason = 'hang' | 'build-timeout' | 'navigated' | 'flood' | 'invalid';

/** What the host did after replacing a runner. */
export interface Restart {
  readonly reason: RestartReason;
  /** The load that was in flight, if any (the likely cause). */
  readonly pending: LoadCommand | null;
  /**
   * `'last-good'`: the last good program was loaded again (`playing` says how);
   * `'retry'`: the pending load is built again with {@link SLOW_BUILD_MS};
   * `'none'`: nothing is loaded (no good program, or the good one itself kept failing).
   */
  readonly restored: 'last-good' | 'retry' | 'none';
  readonly playing: boolean;
}

/** Callbacks of a {@link RunnerHost}. */
export interface RunnerHostEvents {
  /** Every valid runner message of the current runner (after the host's own bookkeeping). */
  message(msg: FromRunner): void;
  /** The runner was replaced. */
  restarted(restart: Restart): void;
}

/** Options of one load. */
export interface LoadOptions {
  readonly frame: number;
  readonly playing: boolean;
  readonly speed: number;
  readonly repeat: boolean;
  /** Build limit in ms ({@link BUILD_MS} unless given). */
  readonly budget?: number;
}

interface Pending {
  /** When it was sent, or when the runner last gave a sign of life for it. */
  sentAt: number;
  /** How long the runner may stay silent. */
  limit: number;
  /** When the current build step began, and how long it may take in all. */
  stepStart: number;
  cap: number;
  step: string | null;
  readonly command: Command;
}

/** One runner iframe and its channel. */
interface Runner {
  readonly iframe: HTMLIFrameElement;
  port: MessagePort | null;
  loads: number;
  ready: boolean;
  /** Messages read in the current one-second window, and all received in it. */
  read: number;
  received: number;
  windowStart: number;
  invalid: number;
  dead: boolean;
}

/** The runner iframe and its channel. */
export class RunnerHost {
  private runner: Runner | null = null;
  private queue: Command[] = [];
  private seq = 0;
  private pending = new Map<number, Pending>();
  private lastBeat = 0;
  private lastWatch = 0;
  private lastGood: LoadCommand | null = null;
  private inFlight: LoadCommand | null = null;
  /** Build limit of each load id sent. */
  private budgets = new Map<number, number>();
  /** Loads sent again by a restart (never retried a second time). */
  private retries = new Set<number>();
  /** Latest known frame and play state, for restarts. */
  private frame = 0;
  private playing = false;
  private loadId = 0;
  /** Restarts in a row caused by the last good program itself (not by an edit). */
  private goodFailures = 0;
  /** Decaying maxima of the runner's reported command times and of its heartbeat gaps (ms). */
  private slowestCommand = 0;
  private slowestBeat = 0;
  /** Times restarted (for the UI and tests). */
  restarts = 0;
  /** Reports dropped unread (over the rate) and dropped as malformed, over all runners. */
  dropped = 0;
  rejected = 0;
  /** The last malformed report's fault (for the console and tests). */
  lastRejection: string | null = null;
  /** Whether any runner ever said hello. */
  private everReady = false;
  /** Load the runner from the editor's own site (the isolated site did not load). */
  private sameSite = false;
  /** Listeners added by {@link listen}. */
  private readonly listeners = new Set<Partial<RunnerHostEvents>>();

  constructor(
    private readonly container: HTMLElement,
    /**
     * The runner page's URL for the n-th runner started (a fresh site per restart isolates hangs);
     * `sameSite` asks for the plain same-site URL (used when the other site never answered).
     */
    private readonly url: (n: number, sameSite: boolean) => string,
    private readonly events: RunnerHostEvents,
  ) {
    document.addEventListener('visibilitychange', () => {
      // Timers in a hidden tab are throttled: do not mistake that for a hang.
      this.shiftDeadlines(Infinity);
    });
    this.lastWatch = performance.now();
    setInterval(() => this.watch(), WATCH_INTERVAL_MS);
    this.start();
  }

  /** The iframe element. */
  get element(): HTMLIFrameElement | null {
    return this.runner?.iframe ?? null;
  }

  /**
   * Sends a command (queued until the runner said hello). Returns its sequence number, which the
   * runner's reply to it carries, or `null` when it was queued.
   */
  send(command: Command): number | null {
    const r = this.runner;
    if (!r || !r.ready || !r.port) {
      // Only the newest load matters; transport commands before hello are replayed in order.
      if (command.type === 'load') this.queue = this.queue.filter((c) => c.type !== 'load');
      this.queue.push(command);
      return null;
    }
    const seq = ++this.seq;
    // An export reads the drawing buffer back from the GPU: the runner's own work, slow on software GL.
    const limit = command.type === 'load' ? (this.budgets.get(command.id) ?? BUILD_MS) : command.type.startsWith('export') ? RUNNER_STEP_MS : this.paced(WATCHDOG_MS, this.slowestCommand);
    const now = performance.now();
    this.pending.set(seq, { sentAt: now, limit, stepStart: now, cap: Infinity, step: null, command });
    if (command.type === 'load') this.inFlight = command;
    r.port.postMessage({ ...command, kinema: TAG, seq });
    return seq;
  }

  /**
   * Adds a listener of every valid message and every restart, besides the host's own events (the
   * export dialog follows its replies this way); returns its removal.
   */
  listen(events: Partial<RunnerHostEvents>): () => void {
    this.listeners.add(events);
    return () => this.listeners.delete(events);
  }

  /** Whether a runner is connected and has said hello (commands go out at once). */
  get ready(): boolean {
    return this.runner?.ready === true && this.runner.port !== null;
  }

  /** Loads a program; returns its id. */
  load(source: string, options: LoadOptions): number {
    const id = ++this.loadId;
    const budget = options.budget ?? BUILD_MS;
    this.budgets.set(id, budget);
    this.goodFailures = 0;
    this.send({
      type: 'load',
      id,
      source,
      frame: options.frame,
      playing: options.playing,
      speed: options.speed,
      repeat: options.repeat,
      loopLimitMs: budget > BUILD_MS ? SLOW_LOOP_LIMIT_MS : 0,
    });
    return id;
  }

  /** The id of the newest load asked for (by the editor, or by a restart). */
  get latestLoadId(): number {
    return this.loadId;
  }

  /** Notes the current frame (from state reports), for restarts. */
  noteFrame(frame: number): void {
    this.frame = frame;
  }

  private start(): void {
    if (this.runner) this.abandon(this.runner);
    this.pending.clear();
    const iframe = document.createElement('iframe');
    // allow-scripts without allow-same-origin: the program gets an opaque origin, so it cannot
    // reach the editor's DOM, cookies or localStorage; no allow-popups, allow-top-navigation,
    // allow-forms or allow-modals: it cannot open windows, navigate the editor or submit forms.
    iframe.setAttribute('sandbox', 'allow-scripts');
    iframe.setAttribute('data-testid', 'runner');
    iframe.setAttribute('title', 'Program output');
    iframe.setAttribute('referrerpolicy', 'no-referrer');
    iframe.width = '640';
    iframe.height = '400';
    const r: Runner = { iframe, port: null, loads: 0, ready: false, read: 0, received: 0, windowStart: performance.now(), invalid: 0, dead: false };
    iframe.addEventListener('load', () => this.onFrameLoad(r));
    iframe.src = this.url(this.restarts, this.sameSite);
    this.runner = r;
    this.lastBeat = performance.now();
    document.documentElement.dataset['runnerGeneration'] = String(this.restarts);
    this.container.append(iframe);
  }

  /** Stops talking to `r` for good. */
  private abandon(r: Runner): void {
    r.dead = true;
    if (r.port) {
      r.port.onmessage = null;
      r.port.close();
      r.port = null;
    }
    r.iframe.remove();
  }

  private onFrameLoad(r: Runner): void {
    if (r.dead || r !== this.runner) return;
    r.loads++;
    if (r.loads > 1) {
      // The frame navigated (the program went elsewhere or reloaded): it gets nothing more.
      this.replace('navigated');
      return;
    }
    const channel = new MessageChannel();
    r.port = channel.port1;
    channel.port1.onmessage = (e: MessageEvent<unknown>) => this.onPortMessage(r, e);
    // The one window message: no program has run in the frame yet, so this is the runner page.
    r.iframe.contentWindow?.postMessage({ kinema: TAG, type: 'connect' }, '*', [channel.port2]);
  }

  private onPortMessage(r: Runner, e: MessageEvent<unknown>): void {
    if (r.dead || r !== this.runner) return;
    const now = performance.now();
    if (now - r.windowStart >= 1000) {
      r.windowStart = now;
      r.read = 0;
      r.received = 0;
    }
    r.received++;
    if (r.received > FLOOD_MESSAGES_PER_SECOND) {
      this.replace('flood');
      return;
    }
    if (r.read >= MAX_MESSAGES_PER_SECOND) {
      // Dropped without reading `e.data`: the browser does not even deserialise it.
      this.dropped++;
      return;
    }
    r.read++;
    const gap = now - this.lastBeat;
    const data = e.data;
    const msg = parseRunnerMessage(data);
    if (!msg) {
      this.rejected++;
      this.lastRejection = whyInvalid(data);
      document.documentElement.dataset['rejected'] = String(this.rejected);
      if (++r.invalid > MAX_INVALID) this.replace('invalid');
      return;
    }
    this.lastBeat = now;
    if (msg.type === 'heartbeat') this.slowestBeat = Math.max(gap, this.slowestBeat * 0.9);
    switch (msg.type) {
      case 'hello': {
        if (r.ready) return;
        r.ready = true;
        this.everReady = true;
        const queued = this.queue;
        this.queue = [];
        for (const c of queued) this.send(c);
        break;
      }
      case 'ack': {
        const done = this.pending.get(msg.seq);
        // Loads have limits of their own (per step); the pace is that of transport commands.
        if (done && done.command.type !== 'load') this.slowestCommand = Math.max(msg.ms, this.slowestCommand * 0.9);
        this.pending.delete(msg.seq);
        // Commands queued behind a load waited for it: their time starts now.
        if (done?.command.type === 'load') for (const p of this.pending.values()) p.sentAt = now;
        break;
      }
      case 'progress':
        for (const p of this.pending.values()) {
          if (p.command.type !== 'load' || p.command.id !== msg.id) continue;
          p.sentAt = now;
          if (p.step === msg.step) continue; // a sign of life within the step: its cap still holds
          const budget = this.budgets.get(msg.id) ?? BUILD_MS;
          const program = PROGRAM_STEPS.includes(msg.step);
          p.step = msg.step;
          p.stepStart = now;
          p.limit = program ? budget : RUNNER_STEP_MS;
          p.cap = program ? Math.max(budget, SLOW_BUILD_MS) : RUNNER_STEP_MS;
        }
        break;
      case 'loaded':
        if (this.inFlight?.id === msg.id) {
          if (msg.ok) {
            this.lastGood = this.inFlight;
            this.playing = this.inFlight.playing;
          }
          this.inFlight = null;
        }
        break;
      case 'state':
        this.frame = msg.state.frame;
        this.playing = msg.state.playing;
        break;
    }
    this.events.message(msg);
    for (const l of this.listeners) l.message?.(msg);
  }

  /** `base`, or {@link PACE_FACTOR} × the runner's recent slowest, within {@link SLOW_BUILD_MS}. */
  private paced(base: number, slowest: number): number {
    return Math.min(SLOW_BUILD_MS, Math.max(base, PACE_FACTOR * slowest));
  }

  /** Moves every deadline on by `ms` (all of them to now for `Infinity`). */
  private shiftDeadlines(ms: number): void {
    const now = performance.now();
    this.lastBeat = ms === Infinity ? now : Math.min(now, this.lastBeat + ms);
    for (const p of this.pending.values()) p.sentAt = ms === Infinity ? now : Math.min(now, p.sentAt + ms);
  }

  private watch(): void {
    const now = performance.now();
    // A late tick means the editor itself was kept from running: the runner was too.
    const lag = now - this.lastWatch - WATCH_INTERVAL_MS;
    this.lastWatch = now;
    if (lag > 50) this.shiftDeadlines(lag);
    const r = this.runner;
    if (document.hidden || !r) return;
    // While a load builds (synchronously) the runner sends no heartbeat and answers nothing else:
    // the limits of its steps stand in for both. So for an export (a frame, or the PNG): its
    // read-back from the GPU waits for a software rasteriser shared with the editor's own page,
    // however long that is busy, and it has the runner's long limit instead.
    const pending = [...this.pending.values()];
    const building = pending.filter((p) => p.command.type === 'load' || p.command.type === 'export' || p.command.type === 'export-frame');
    let late = (building.length > 0 ? building : pending).some((p) => now - p.sentAt > p.limit || now - p.stepStart > p.cap);
    if (r.ready && building.length === 0 && now - this.lastBeat > this.paced(WATCHDOG_MS + 500, this.slowestBeat)) late = true;
    // A runner that never says hello (a crash while starting, or a host name the browser does not
    // resolve) counts as hung too; if none ever did, fall back to the editor's own site.
    if (!r.ready && now - this.lastBeat > HELLO_TIMEOUT_MS) {
      late = true;
      if (!this.everReady) this.sameSite = true;
    }
    if (late) this.replace(this.inFlight && r.ready ? 'build-timeout' : 'hang');
  }

  /** Replaces the current runner and decides what the new one runs. */
  private replace(reason: RestartReason): void {
    const neverStarted = !this.runner?.ready;
    const pendingLoad = this.inFlight;
    this.inFlight = null;
    this.restarts++;
    // Commands queued for a runner that never started are still wanted by the next one.
    if (!neverStarted) this.queue = [];
    this.start();
    if (neverStarted && reason === 'hang') return;
    let restored: Restart['restored'] = 'none';
    let playing = false;
    const retry = (budget: number, loopLimitMs: number): void => {
      if (!pendingLoad) return;
      const id = ++this.loadId;
      this.budgets.set(id, budget);
      this.retries.add(id);
      this.send({ ...pendingLoad, id, loopLimitMs });
      restored = 'retry';
      playing = pendingLoad.playing;
    };
    const retried = pendingLoad !== null && this.retries.has(pendingLoad.id);
    if (pendingLoad && !retried && reason === 'navigated') {
      // Builds run synchronously and navigation comes after them, so the frame was navigated by
      // the program that was live, not by the edit on its way: that edit goes to the new runner.
      retry(this.budgets.get(pendingLoad.id) ?? BUILD_MS, pendingLoad.loopLimitMs);
    } else if (pendingLoad && !retried && !this.lastGood && reason === 'build-timeout') {
      // Nothing good to fall back on: perhaps the build is just slow. Once more, with time.
      retry(SLOW_BUILD_MS, SLOW_LOOP_LIMIT_MS);
    } else if (this.lastGood) {
      // The edit in flight was the likely cause: the last good program plays on as it did. When
      // nothing was in flight the good program itself failed: it comes back paused, and after it
      // failed twice in a row it does not come back at all.
      if (!pendingLoad) this.goodFailures++;
      if (this.goodFailures <= 1) {
        playing = pendingLoad ? this.playing : false;
        const id = ++this.loadId;
        this.budgets.set(id, SLOW_BUILD_MS);
        this.send({ ...this.lastGood, id, frame: this.frame, playing, loopLimitMs: 0 });
        restored = 'last-good';
      }
    }
    const restart: Restart = { reason, pending: pendingLoad, restored, playing };
    this.events.restarted(restart);
    for (const l of this.listeners) l.restarted?.(restart);
  }
}
