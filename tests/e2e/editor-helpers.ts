/**
 * Shared steps of the editor page's browser tests: pasting a program, reading the editor's text,
 * waiting for the ready flag after a run, and finding a word on screen.
 */
import type { Page } from 'puppeteer';
import { EVENT_TIMEOUT } from './helpers.js';

/** Clears the page's ready and last-load flags so the next load can be awaited. */
export async function clearFlags(target: Page): Promise<void> {
  await target.evaluate(() => {
    delete document.documentElement.dataset.ready;
    delete document.documentElement.dataset.lastLoad;
    delete document.documentElement.dataset.errorMarker;
  });
}

/** Waits for the ready flag after {@link clearFlags}. */
export async function waitReadyAgain(target: Page): Promise<void> {
  await target.waitForFunction(() => document.documentElement.dataset.ready === 'true', { timeout: EVENT_TIMEOUT, polling: 50 });
}

/** Waits until the TypeScript worker has its types (`data-types="ready"`). */
export async function waitTypes(target: Page): Promise<void> {
  await target.waitForFunction(() => document.documentElement.dataset.types === 'ready', { timeout: EVENT_TIMEOUT, polling: 100 });
}

/** Replaces the whole document, as a paste does (no auto-indent, no bracket closing). */
export async function pasteProgram(target: Page, source: string): Promise<void> {
  await target.click('[data-testid="editor"] .cm-content');
  await target.keyboard.down('Control');
  await target.keyboard.press('KeyA');
  await target.keyboard.up('Control');
  await target.$eval(
    '[data-testid="editor"] .cm-content',
    (el, text) => {
      const data = new DataTransfer();
      data.setData('text/plain', text);
      el.dispatchEvent(new ClipboardEvent('paste', { clipboardData: data, bubbles: true, cancelable: true }));
    },
    source,
  );
}

/** The editor's text, from its rendered lines (the test programs are short enough to be all rendered). */
export function editorText(target: Page): Promise<string> {
  return target.$$eval('[data-testid="editor"] > .cm-scroller .cm-line', (lines) => lines.map((line) => line.textContent ?? '').join('\n'));
}

/** Presses `key` with Control held. */
export async function withControl(target: Page, key: Parameters<Page['keyboard']['press']>[0]): Promise<void> {
  await target.keyboard.down('Control');
  await target.keyboard.press(key);
  await target.keyboard.up('Control');
}

/** Moves the editor's cursor to the end of the document (clicking the last line's end). */
export async function cursorToEnd(target: Page): Promise<void> {
  await target.click('[data-testid="editor"] .cm-content');
  await withControl(target, 'End');
}

/**
 * The viewport point at the middle of the `nth` occurrence (0-based) of `word` in the editor's
 * 1-based line `line`.
 */
export async function wordPoint(target: Page, line: number, word: string, nth = 0): Promise<{ x: number; y: number }> {
  const point = await target.$$eval(
    '[data-testid="editor"] > .cm-scroller .cm-line',
    (lines, line, word, nth) => {
      const el = lines[line - 1];
      if (!el) return null;
      const walker = document.createTreeWalker(el, NodeFilter.SHOW_TEXT);
      // Offsets of each text node within the line's text.
      const nodes: { node: Text; start: number }[] = [];
      let text = '';
      for (let n = walker.nextNode(); n; n = walker.nextNode()) {
        nodes.push({ node: n as Text, start: text.length });
        text += (n as Text).data;
      }
      let at = -1;
      for (let k = 0; k <= nth; k++) at = text.indexOf(word, at + 1);
      if (at < 0) return null;
      const middle = at + Math.floor(word.length / 2);
      const hit = [...nodes].reverse().find((x) => x.start <= middle);
      if (!hit) return null;
      const range = document.createRange();
      range.setStart(hit.node, middle - hit.start);
      range.setEnd(hit.node, Math.min(hit.node.data.length, middle - hit.start + 1));
      const r = range.getBoundingClientRect();
      return { x: r.left + r.width / 2, y: r.top + r.height / 2 };
    },
    line,
    word,
    nth,
  );
  if (!point) throw new Error(`wordPoint: no "${word}" (#${nth}) on line ${line}`);
  return point;
}

/** A test program: a yellow square sliding over a background of colour `hex` (and an optional meta title). */
export function colourProgram(hex: string, title?: string): string {
  return `import { baseWith, linear, map, numberInterp, run, withTime } from '@kinema/core';
import type { Stage } from '@kinema/webgl';
import * as THREE from 'three';
${title === undefined ? '' : `\nexport const meta = { title: '${title}', description: 'A test program.' };\n`}
const slide = linear(numberInterp, -1.5, 1.5);

export default function (stage: Stage) {
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(${hex});
  const camera = new THREE.OrthographicCamera(-2, 2, 1.25, -1.25, 0.1, 10);
  camera.position.z = 5;
  const box = new THREE.Mesh(new THREE.PlaneGeometry(1, 1), new THREE.MeshBasicMaterial({ color: 0xffcc00 }));
  scene.add(box);
  stage.show(scene, camera);
  return run(withTime(map(slide, (x) => () => { box.position.x = x; }), stage.time), baseWith(30));
}`;
}

/** Sets the value of the form field `data-testid="testid"` as typing would (an `input` event follows). */
export async function setField(target: Page, testid: string, value: string): Promise<void> {
  await target.$eval(
    `[data-testid="${testid}"]`,
    (el, v) => {
      (el as HTMLInputElement).value = v;
      el.dispatchEvent(new Event('input', { bubbles: true }));
    },
    value,
  );
}
