/**
 * The editor's "Embed" snippet: an `<iframe>` of the runner page playing a program from its URL
 * (`runner.html#code=<share code>`), sandboxed as the editor's own runner is. Law: the snippet's
 * `src` carries exactly the given share code, so decoding it (`decodeSharedProgram`) gives back
 * the program the code was made from; attribute text is HTML-escaped.
 * @module
 */

/** Options of {@link embedSnippet}. */
export interface EmbedSnippetOptions {
  /** The frame's width and height in CSS pixels. Default 640 × 400 (the runner's canvas fits the frame). */
  readonly width?: number;
  readonly height?: number;
  /** The iframe's accessible title. Default "Kinema program". */
  readonly title?: string;
}

function escapeAttr(s: string): string {
  return s.replace(/&/g, '&amp;').replace(/"/g, '&quot;').replace(/</g, '&lt;').replace(/>/g, '&gt;');
}

/** The runner URL next to the page `pageHref` that plays the program of share code `code`. */
export function embedUrl(pageHref: string, code: string): string {
  const url = new URL('./runner.html', pageHref);
  url.search = '';
  url.hash = `code=${code}`;
  return url.href;
}

/** The `<iframe>` snippet that plays the program of share code `code` from the runner next to `pageHref`. */
export function embedSnippet(pageHref: string, code: string, options: EmbedSnippetOptions = {}): string {
  const width = options.width ?? 640;
  const height = options.height ?? 400;
  const title = options.title ?? 'Kinema program';
  return `<iframe src="${escapeAttr(embedUrl(pageHref, code))}" width="${width}" height="${height}" sandbox="allow-scripts" style="border: 0" title="${escapeAttr(title)}"></iframe>`;
}
