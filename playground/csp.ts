/**
 * The Content-Security-Policies of the playground's two pages, shipped as a `<meta>` in each page
 * (static hosts send no headers) and, by `vite preview` and the dev server, as a header too.
 *
 * - **Editor** (`index.html`): its own scripts, styles and worker; it frames only the runner's
 *   sites; it connects only to itself (the dev server's hot reload); no plugins, forms or
 *   `<base>`.
 * - **Runner** (`runner.html`): its own script plus `'unsafe-eval'` (programs are evaluated
 *   there); images, media and fonts only from itself, `data:` and `blob:` URLs; **no network**
 *   (`connect-src` allows only `data:`/`blob:`, so `fetch`, beacons, WebSockets and `import()` of
 *   other origins fail). A program loads assets as `data:` URLs, `blob:` URLs of bytes it made,
 *   or by generating them in code.
 * @module
 */

/** Where the runner pages may be served from, besides the editor's own site. */
export interface CspOptions {
  /** `VITE_RUNNER_URL` (`{n}` in its host counts restarts), if the runner has sites of its own. */
  readonly runnerUrl?: string | undefined;
  /** The dev server: its hot-reload client connects back over a WebSocket. */
  readonly dev?: boolean;
}

/** The frame-src sources of the runner: loopback `r<n>.localhost` sites, and `runnerUrl`'s. */
export function runnerSources(runnerUrl: string | undefined): string[] {
  // On a loopback host the editor loads the runner from r<n>.localhost (a process of its own).
  const sources = ["'self'", 'http://*.localhost:*', 'http://localhost:*', 'http://127.0.0.1:*'];
  if (runnerUrl) {
    const url = new URL(runnerUrl.replaceAll('{n}', '0'));
    const host = runnerUrl.includes('{n}') && new URL(runnerUrl.replaceAll('{n}', 'x')).hostname !== url.hostname ? `*.${url.hostname.split('.').slice(1).join('.')}` : url.hostname;
    sources.push(`${url.protocol}//${host}${url.port ? `:${url.port}` : ''}`);
  }
  return sources;
}

function policy(directives: Record<string, readonly string[]>): string {
  return Object.entries(directives)
    .map(([k, v]) => `${k} ${v.join(' ')}`)
    .join('; ');
}

/** The editor page's policy. */
export function editorCsp(options: CspOptions = {}): string {
  return policy({
    'default-src': ["'none'"],
    'script-src': ["'self'"],
    'worker-src': ["'self'"],
    'connect-src': ["'self'"],
    'img-src': ["'self'", 'data:', 'blob:'],
    'style-src': ["'self'", "'unsafe-inline'"],
    'font-src': ["'self'", 'data:'],
    'frame-src': runnerSources(options.runnerUrl),
    'manifest-src': ["'self'"],
    'base-uri': ["'none'"],
    'form-action': ["'none'"],
    'object-src': ["'none'"],
  });
}

/** The runner page's policy. */
export function runnerCsp(options: CspOptions = {}): string {
  return policy({
    'default-src': ["'none'"],
    'script-src': ["'self'", "'unsafe-eval'"],
    'style-src': ["'self'", "'unsafe-inline'"],
    'img-src': ["'self'", 'data:', 'blob:'],
    'media-src': ["'self'", 'data:', 'blob:'],
    'font-src': ["'self'", 'data:'],
    // The dev server's hot-reload socket is the only connection the dev runner makes.
    'connect-src': options.dev ? ["'self'", 'data:', 'blob:'] : ['data:', 'blob:'],
    'base-uri': ["'none'"],
    'form-action': ["'none'"],
    'object-src': ["'none'"],
  });
}

/**
 * The docs site's policy (`docs/`, TypeDoc's pages, served by `docs-plugin.ts`): its own scripts
 * and styles, the inline scripts whose `hashes` are given (TypeDoc's theme switch), images and
 * fonts from itself or `data:`; no frames, no plugins, no forms, no `<base>`.
 */
export function docsCsp(hashes: readonly string[] = []): string {
  return policy({
    'default-src': ["'none'"],
    'script-src': ["'self'", ...hashes],
    'style-src': ["'self'", "'unsafe-inline'"],
    'img-src': ["'self'", 'data:'],
    'font-src': ["'self'", 'data:'],
    'connect-src': ["'self'"],
    'base-uri': ["'none'"],
    'form-action': ["'none'"],
    'object-src': ["'none'"],
  });
}
