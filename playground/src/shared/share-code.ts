/**
 * Share links carry the program as lz-string's `compressToEncodedURIComponent` text. A link comes
 * from a stranger, and LZ text of a few dozen kilobytes can expand to tens of megabytes, so the
 * editor never calls lz-string's unbounded decoder on it: {@link decodeSharedProgram} is a
 * decoder of the same format that stops as soon as the output passes a limit. Its work and memory
 * are linear in `min(output, limit)`: every dictionary entry is at most one character longer than
 * an entry already written out.
 * @module
 */

/** The longest program a share link may carry, in characters (UTF-16 code units). */
export const MAX_SHARED_SOURCE = 256 * 1024;
/** The longest `code=` text the editor reads, in characters. */
export const MAX_SHARED_CODE = 512 * 1024;

const ALPHABET = 'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+-$';
const VALUE = new Map<string, number>([...ALPHABET].map((c, i) => [c, i]));

/** What {@link decodeSharedProgram} found. */
export type SharedProgram = { readonly ok: true; readonly source: string } | { readonly ok: false; readonly reason: string };

/** Thrown when the output passes the limit. */
class TooLong extends Error {}

/**
 * Decodes lz-string `compressToEncodedURIComponent` text, refusing input longer than
 * {@link MAX_SHARED_CODE} and output longer than `maxChars`.
 */
export function decodeSharedProgram(code: string, maxChars = MAX_SHARED_SOURCE): SharedProgram {
  if (code.length > MAX_SHARED_CODE) {
    return { ok: false, reason: `The link's program is ${code.length} characters of compressed text; links may carry at most ${MAX_SHARED_CODE}.` };
  }
  const input = code.replace(/ /g, '+');
  try {
    const source = decode(input, maxChars);
    if (source === null || source === '') return { ok: false, reason: 'The link does not contain a readable program.' };
    return { ok: true, source };
  } catch (e) {
    if (e instanceof TooLong) return { ok: false, reason: `The link's program expands to more than ${maxChars} characters, so it was not opened.` };
    throw e;
  }
}

function decode(input: string, maxChars: number): string | null {
  if (input.length === 0) return null;
  // Bits are read most significant first from 6-bit characters; values are assembled LSB first.
  let index = 0;
  let current = 0;
  let mask = 0;
  const bit = (): number => {
    if (mask === 0) {
      if (index >= input.length) return 0; // past the end reads zeros, like lz-string
      const v = VALUE.get(input.charAt(index++));
      current = v ?? 0;
      mask = 32;
    }
    const b = current & mask ? 1 : 0;
    mask >>= 1;
    return b;
  };
  const read = (n: number): number => {
    let v = 0;
    for (let p = 0; p < n; p++) v |= bit() << p;
    return v;
  };

  const dictionary: string[] = ['', '', ''];
  let numBits = 3;
  let enlargeIn = 4;
  let written = 0;
  const out: string[] = [];
  const emit = (s: string): void => {
    written += s.length;
    if (written > maxChars) throw new TooLong();
    out.push(s);
  };

  let first: string;
  switch (read(2)) {
    case 0:
      first = String.fromCharCode(read(8));
      break;
    case 1:
      first = String.fromCharCode(read(16));
      break;
    default:
      return '';
  }
  dictionary.push(first);
  let w = first;
  emit(first);
  for (;;) {
    // lz-string gives up ("") when it runs past the end of its input without an end marker.
    if (index > input.length || (index === input.length && mask === 0)) return '';
    let c = read(numBits);
    if (c === 0 || c === 1) {
      dictionary.push(String.fromCharCode(read(c === 0 ? 8 : 16)));
      c = dictionary.length - 1;
      if (--enlargeIn === 0) {
        enlargeIn = 2 ** numBits;
        numBits++;
      }
    } else if (c === 2) {
      return out.join('');
    }
    let entry: string;
    if (c < dictionary.length && c > 2) entry = dictionary[c] as string;
    else if (c === dictionary.length) entry = w + w.charAt(0);
    else return null;
    emit(entry);
    dictionary.push(w + entry.charAt(0));
    w = entry;
    if (--enlargeIn === 0) {
      enlargeIn = 2 ** numBits;
      numBits++;
    }
  }
}
