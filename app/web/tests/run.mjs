// Kamiori's browser tests: the built site (app/web/build.sh) in Debian's headless Chromium, driven with real
// touch sequences (DevTools Input.dispatchTouchEvent) and a pen (DevTools mouse events of pointerType "pen"),
// each checked through window.kamiori.snapshot() and saved as a screenshot. Runs once per backend.
//
//   node app/web/tests/run.mjs              KAMIORI_WEB_BACKENDS=webgpu,webgl (default)  KAMIORI_WEB_ONLY=fold
import fs from 'node:fs';
import path from 'node:path';
import assert from 'node:assert/strict';
import { chromium } from 'playwright-core';
import {
  FLAGS, SITE, startServer, openApp, waitReady, snapshot, toScreen, frame, touch, fingerDrag, penStroke, ops, lift,
} from './lib.mjs';

const BACKENDS = (process.env.KAMIORI_WEB_BACKENDS || 'webgpu,webgl').split(',').filter(Boolean);
const ONLY = process.env.KAMIORI_WEB_ONLY;
const SHOTS = process.env.KAMIORI_WEB_SHOTS || path.join(SITE, '..', 'web-shots');
const FIXTURES = new URL('./fixtures/', import.meta.url);

const near = (a, b, eps, what) => assert.ok(Math.abs(a - b) <= eps, `${what}: ${a} is not within ${eps} of ${b}`);
const shot = (t, name) => t.page.screenshot({ path: path.join(SHOTS, `${t.backend}-${name}.png`) });

const tests = {
  /** The creased sheet (opened by ?open=) folded in half by one finger; the fold survives a reload. */
  async 'fold in half with one finger'(browser, backend) {
    const t = await openApp(browser, backend, '&open=/fixtures/creased.json');
    assert.equal(ops(await snapshot(t)).length, 1, '?open= loaded the creased sheet');
    await fingerDrag(t, new Map(), 1, [0.5, 0.9], [0.5, 0.1], 14);
    const snap = await snapshot(t);
    const fold = ops(snap).at(-1);
    assert.equal(fold.op, 'fold', `the finger folded: ${JSON.stringify(snap.script)}`);
    assert.ok(Math.abs(fold.angle) >= 150, `folded about flat: ${fold.angle}`);
    await frame(t);
    await shot(t, 'fold-in-half');
    await t.page.goto(`${browser.kamioriBase}/?backend=${backend}`); // a reload, without ?open=
    await waitReady(t);
    assert.deepEqual((await snapshot(t)).script, snap.script, 'the document came back from localStorage');
    return t;
  },

  /** A pen stroke creases (with the page's pressure and tilt), then a finger folds along the new crease. */
  async 'pen crease with pressure, then a finger fold'(browser, backend) {
    const t = await openApp(browser, backend);
    await penStroke(t, [-0.03, 0.5], [1.03, 0.5], 12, [0.2, 0.8], [25, -15]);
    let snap = await snapshot(t);
    const crease = ops(snap).at(-1);
    assert.equal(crease?.op, 'crease', `the pen creased: ${JSON.stringify(snap.script)}`);
    near(crease.from[1], 0.5, 0.02, 'crease start y');
    near(crease.to[1], 0.5, 0.02, 'crease end y');
    const p = snap.pen.pressures;
    assert.ok(p.length >= 10, `pen events reached the pipeline: ${p}`);
    assert.ok(Math.min(...p) < 0.45 && Math.max(...p) > 0.6 && Math.max(...p) < 1, `the pressure ramped: ${p}`);
    assert.deepEqual(snap.pen.tilt_deg, [25, -15], 'tilt read from the pointer events');
    await shot(t, 'pen-crease');
    await fingerDrag(t, new Map(), 1, [0.5, 0.9], [0.5, 0.1], 14);
    snap = await snapshot(t);
    assert.equal(ops(snap).at(-1).op, 'fold', `a finger folds once a pen has creased: ${JSON.stringify(snap.script)}`);
    await shot(t, 'pen-crease-finger-fold');
    return t;
  },

  /** A second finger that lands on the paper during a fold pins it: the fold is recorded between pin and unpin. */
  async 'second finger pins during a fold'(browser, backend) {
    const t = await openApp(browser, backend, '&open=/fixtures/creased.json');
    const fingers = new Map();
    await fingerDrag(t, fingers, 1, [0.5, 0.9], [0.5, 0.1], 14, {
      during: async (i) => {
        if (i === 5) {
          fingers.set(2, await toScreen(t, [0.25, 0.2]));
          await touch(t, 'touchStart', fingers);
          await frame(t);
        }
        if (i === 10) await shot(t, 'pin-mid-fold');
      },
      up: false,
    });
    fingers.delete(1);
    await lift(t, fingers); // the fold ends while the second finger still holds
    fingers.delete(2);
    await lift(t, fingers);
    const snap = await snapshot(t);
    const names = ops(snap).map((o) => o.op);
    assert.deepEqual(names, ['crease', 'pin', 'fold', 'unpin'], `pinned around the fold: ${JSON.stringify(snap.script)}`);
    const pin = ops(snap)[1];
    near(pin.at[0], 0.25, 0.03, 'pin x');
    near(pin.at[1], 0.2, 0.03, 'pin y');
    await shot(t, 'pin-after-fold');
    return t;
  },

  /** Two fingers on the table (off the paper) pan, then pinch: the camera moves, the document does not. */
  async 'two fingers on the table move the camera'(browser, backend) {
    const t = await openApp(browser, backend);
    const before = await snapshot(t);
    const [[l, top], [r]] = before.camera.free_css;
    const y = (top + before.camera.free_css[1][1]) / 2;
    const a = [l + 30, y], b = [r - 30, y];
    const paper = [await toScreen(t, [0, 0.5]), await toScreen(t, [1, 0.5])];
    assert.ok(a[0] < paper[0][0] && b[0] > paper[1][0], `both fingers off the paper: ${a} ${b} ${paper}`);
    const fingers = new Map([[1, a], [2, b]]);
    await touch(t, 'touchStart', new Map([[1, a]]));
    await touch(t, 'touchStart', fingers);
    for (let i = 1; i <= 10; i++) {
      fingers.set(1, [a[0] + 6 * i, a[1] + 4 * i]);
      fingers.set(2, [b[0] + 6 * i, b[1] + 4 * i]);
      await touch(t, 'touchMove', fingers);
      await frame(t);
    }
    await touch(t, 'touchEnd', new Map());
    await frame(t);
    const panned = await snapshot(t);
    const moved = Math.hypot(...panned.camera.target.map((v, i) => v - before.camera.target[i]));
    assert.ok(moved > 0.02, `the camera panned: ${JSON.stringify(before.camera)} -> ${JSON.stringify(panned.camera)}`);
    assert.deepEqual(panned.script, before.script, 'the document did not change');
    await shot(t, 'camera');
    return t;
  },

  /** ?demo=URL plays a fold script to its end. */
  async 'demo plays a script'(browser, backend) {
    const t = await openApp(browser, backend, '&demo=/fixtures/fold-in-half.json');
    await t.page.waitForFunction(() => window.kamiori.snapshot().demo_done === true, null, { timeout: 30000 });
    const snap = await snapshot(t);
    assert.deepEqual(ops(snap).map((o) => o.op), ['crease', 'fold'], JSON.stringify(snap.script));
    await frame(t);
    await shot(t, 'demo');
    return t;
  },

  /** A file dropped on the page opens; the Open button shows the browser's file picker. */
  async 'files: drop and the file picker'(browser, backend) {
    const t = await openApp(browser, backend);
    const text = fs.readFileSync(new URL('fold-in-half.json', FIXTURES), 'utf8');
    await t.page.evaluate((text) => {
      const dt = new DataTransfer();
      dt.items.add(new File([text], 'fold-in-half.json', { type: 'application/json' }));
      document.dispatchEvent(new DragEvent('drop', { dataTransfer: dt, bubbles: true, cancelable: true }));
    }, text);
    await t.page.waitForFunction(() => window.kamiori.snapshot().script.steps.length === 1, null, { timeout: 10000 });
    const snap = await snapshot(t);
    assert.deepEqual(ops(snap).map((o) => o.op), ['crease', 'fold']);
    assert.match(snap.message ?? '', /Opened fold-in-half\.json/);
    // "Open" is the right half of the first row of the right panel.
    const [, [freeRight]] = snap.camera.free_css;
    const chooser = t.page.waitForEvent('filechooser', { timeout: 10000 });
    await t.page.touchscreen.tap(freeRight + (t.page.viewportSize().width - freeRight) * 0.75, 30);
    const picker = await chooser;
    await picker.setFiles(new URL('creased.json', FIXTURES).pathname);
    await t.page.waitForFunction(() => window.kamiori.snapshot().script.steps[0]?.ops.length === 1, null, { timeout: 10000 });
    await frame(t);
    await shot(t, 'files');
    return t;
  },
};

fs.mkdirSync(SHOTS, { recursive: true });
const server = await startServer();
const browser = await chromium.launch({ executablePath: process.env.KAMIORI_CHROMIUM || '/usr/bin/chromium', args: FLAGS });
browser.kamioriBase = server.url;
let failed = 0;
for (const backend of BACKENDS) {
  for (const [name, test] of Object.entries(tests)) {
    if (ONLY && !name.includes(ONLY)) continue;
    const started = Date.now();
    let t;
    try {
      t = await test(browser, backend);
      const s = await snapshot(t);
      console.log(`ok   ${backend} ${name} (${Date.now() - started} ms; first frame ${Math.round(s.first_frame_ms)} ms, `
        + `frame ${s.frame_ms_avg.toFixed(1)} ms avg / ${s.frame_ms_max.toFixed(1)} max, ${s.adapter})`);
      if (t.errors.length) console.log(`     console errors: ${t.errors.join(' | ').slice(0, 500)}`);
    } catch (e) {
      failed++;
      console.log(`FAIL ${backend} ${name} (${Date.now() - started} ms): ${e.message}`);
    } finally {
      for (const c of browser.contexts()) await c.close();
    }
  }
}
await browser.close();
server.close();
console.log(failed ? `${failed} browser test(s) failed` : `all browser tests passed; screenshots in ${SHOTS}`);
process.exit(failed ? 1 : 0);
