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
  widgetRows, fileButton, tapWidget, saveBy, decodePng, decodeGif, dropFile,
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

  /**
   * Frame pacing: a finger folds the creased sheet in half slowly (back and forth, a move every frame, several
   * seconds) and lifts. Each of our frames after the first second of the drag, the lift's included, is timed on the
   * page's clock with where its time went (input handled since the frame before, where a fold that lands runs;
   * the panels; the scene; drawing), and the worst is reported against the 50 ms budget (not asserted: tests
   * never assert on wall-clock time). The page's own frame rate (requestAnimationFrame, set here by SwiftShader
   * drawing and compositing the canvas on the CPU) is reported beside it.
   */
  async 'frame pacing: a slow fold drag and its lift'(browser, backend) {
    const t = await openApp(browser, backend, '&open=/fixtures/creased.json');
    const fingers = new Map();
    await t.page.evaluate(() => {
      window.kamioriRafs = [];
      const loop = (at) => { window.kamioriRafs.push(at); requestAnimationFrame(loop); };
      requestAnimationFrame(loop);
    });
    await fingerDrag(t, fingers, 1, [0.5, 0.9], [0.5, 0.15], 1, { up: false });
    const start = await t.page.evaluate(() => performance.now());
    for (let round = 0; round < 2; round++) {
      await fingerDrag(t, fingers, 1, [0.5, 0.15], [0.5, 0.6], 12, { down: false, up: false });
      await fingerDrag(t, fingers, 1, [0.5, 0.6], [0.5, 0.15], 12, { down: false, up: false });
    }
    fingers.delete(1);
    await lift(t, fingers);
    for (let i = 0; i < 5; i++) await frame(t);
    const [end, rafs] = await t.page.evaluate(() => [performance.now(), window.kamioriRafs]);
    const snap = await snapshot(t);
    assert.equal(ops(snap).at(-1)?.op, 'fold', `the drag folded: ${JSON.stringify(snap.script)}`);
    assert.ok(end - start > 2000, `the drag lasted more than two seconds: ${end - start} ms`);
    const log = snap.frame_log.filter(([at]) => at >= start + 1000 && at <= end);
    assert.ok(log.length >= 40, `frames were logged through the drag: ${log.length}`);
    const worst = log.reduce((a, b) => (b[2] > a[2] ? b : a));
    const gaps = rafs.filter((at) => at >= start + 1000).map((at, i, all) => (i ? at - all[i - 1] : 0)).slice(1).sort((a, b) => a - b);
    t.pacing = `${log.length} frames after the first second: worst ${worst[2].toFixed(1)} ms at ${Math.round(worst[0] - start)} ms `
      + `(input ${worst[3].toFixed(1)}, ui ${worst[4].toFixed(1)}, scene ${worst[5].toFixed(1)}, render ${worst[6].toFixed(1)}); `
      + `the page's frames ${gaps[gaps.length >> 1].toFixed(0)} ms apart (median), ${gaps.at(-1).toFixed(0)} at most`;
    console.log(`     ${backend} pacing: ${t.pacing}`);
    fs.writeFileSync(path.join(SHOTS, `${backend}-pacing-frames.json`), JSON.stringify({ start, log: snap.frame_log, rafs }));
    // Reported, not asserted: tests never assert on wall-clock time (a loaded machine would fail them).
    if (worst[2] > 50) console.log(`     ${backend} pacing: OVER the 50 ms budget`);
    return t;
  },

  /**
   * A shared link (?open=) that is reloaded, as tablets reload background tabs: the folding comes back from
   * localStorage whatever the link asks to open, and the link's file is offered beside it (a tap opens it).
   */
  async 'a reload of a link keeps the folding and offers the file'(browser, backend) {
    const t = await openApp(browser, backend, '&open=/fixtures/creased.json');
    let snap = await snapshot(t);
    assert.equal(ops(snap).length, 1, 'the first visit opens the link');
    assert.equal(snap.offer, null, 'and offers nothing');
    await foldWithAFinger(t, 'reload-link');
    const folded = (await snapshot(t)).script;
    await t.page.reload();
    await waitReady(t);
    snap = await snapshot(t);
    assert.deepEqual(snap.script, folded, 'the reload restored the folding, not the link\'s file');
    assert.equal(snap.offer, 'creased.json', `the link's file is offered: ${snap.message}`);
    await frame(t);
    await shot(t, 'reload-link-offer');
    // The offer's two buttons side by side (the canvas's corner button is a row of its own, recorded twice:
    // its area and its button).
    const offer = (await widgetRows(t, 'Foreground')).find((row) => row.length === 2 && row[0].rect[2] <= row[1].rect[0]);
    if (!offer) throw new Error(`no offer buttons: ${JSON.stringify(snap.widgets)}`);
    await tapWidget(t, offer[0]);
    await t.page.waitForFunction(() => window.kamiori.snapshot().offer === null, null, { timeout: 10000 });
    snap = await snapshot(t);
    assert.equal(ops(snap).length, 1, `a tap opened the link's file: ${JSON.stringify(snap.script)}`);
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

  /**
   * Two fingers on the table pinch: the camera zooms by the ratio of their spreads. Then they twist: the model
   * turns on screen as far as the fingers turned, the same way. The document never changes.
   */
  async 'pinch zooms and a twist turns the view'(browser, backend) {
    const t = await openApp(browser, backend);
    const before = await snapshot(t);
    const [[l, top], [r, bottom]] = before.camera.free_css;
    const c = [(l + r) / 2, (top + bottom) / 2];
    const half = (r - l) / 2 - 50;
    const paper = [await toScreen(t, [0, 0.5]), await toScreen(t, [1, 0.5])];
    assert.ok(c[0] - half < paper[0][0] && c[0] + half > paper[1][0], `both fingers land off the paper: ${paper}`);
    // Pinch in to 0.6 of the spread, about the middle of the free canvas.
    const at = (angle, spread) => [0, 1].map((i) => {
      const s = i === 0 ? -1 : 1;
      return [c[0] + s * spread * Math.cos(angle), c[1] - s * spread * Math.sin(angle)];
    });
    await twoFingers(t, (i) => at(0, half * (1 - 0.4 * i)));
    const pinched = await snapshot(t);
    near(pinched.camera.zoom / before.camera.zoom, 0.6, 0.02, 'zoom ratio after a pinch to 0.6 of the spread');
    assert.deepEqual(pinched.script, before.script, 'a pinch leaves the document');
    await shot(t, 'pinch');
    // Twist by 30 degrees counter-clockwise on screen (y down: the fingers' line turns up on the right).
    const screenAngle = async () => {
      const [o, p] = [await toScreen(t, [0.5, 0.5]), await toScreen(t, [0.9, 0.5])];
      return Math.atan2(-(p[1] - o[1]), p[0] - o[0]) * 180 / Math.PI;
    };
    const angle0 = await screenAngle();
    const spread = half * 0.8;
    await twoFingers(t, (i) => at((30 * Math.PI / 180) * i, spread));
    const twisted = await snapshot(t);
    near((await screenAngle()) - angle0, 30, 3, 'the model turned on screen with the fingers (degrees)');
    near(twisted.camera.zoom / pinched.camera.zoom, 1, 0.02, 'a twist at a constant spread does not zoom');
    assert.deepEqual(twisted.script, before.script, 'a twist leaves the document');
    await shot(t, 'twist');
    return t;
  },

  /**
   * Save, FOLD, CP (SVG, and PNG by its format button) and Picture download their files, each checked byte by
   * byte; the saved script, dropped on a fresh page, opens to the same document.
   */
  async 'downloads: script, FOLD, CP and the picture'(browser, backend) {
    const t = await openApp(browser, backend, '&open=/fixtures/creased.json');
    await fingerDrag(t, new Map(), 1, [0.5, 0.9], [0.5, 0.1], 14);
    const snap = await snapshot(t);
    assert.deepEqual(ops(snap).map((o) => o.op), ['crease', 'fold'], JSON.stringify(snap.script));

    const script = await saveBy(t, 'Save');
    assert.equal(script.name, 'kamiori.json');
    const saved = JSON.parse(script.bytes.toString('utf8'));
    assert.deepEqual(saved, snap.script, 'the downloaded script is the document');
    assert.match((await snapshot(t)).message ?? '', /Saved kamiori\.json/);

    const fold = await saveBy(t, 'FOLD');
    assert.equal(fold.name, 'kamiori.fold');
    const f = JSON.parse(fold.bytes.toString('utf8'));
    assert.equal(f.file_creator, 'kamiori');
    assert.deepEqual(f['kamiori:script'], snap.script, 'the FOLD file carries the script');
    assert.ok(f.faces_vertices.length >= 2 && f.edges_assignment.includes('B'), `a creased sheet: ${fold.bytes}`);
    assert.equal(f.file_frames.length, 1, 'one folded frame per step');

    const svg = await saveBy(t, 'CP');
    assert.equal(svg.name, 'kamiori-cp.svg');
    const svgText = svg.bytes.toString('utf8');
    assert.match(svgText, /^(<\?xml[^>]*>\s*)?<svg[\s>]/, 'an SVG document');
    assert.ok((svgText.match(/<(line|path|polyline)\b/g) ?? []).length >= 2, `lines in the SVG: ${svgText.slice(0, 400)}`);

    const cpPng = await saveBy(t, 'CP', ['PNG']);
    assert.equal(cpPng.name, 'kamiori-cp.png');
    assert.deepEqual([...cpPng.bytes.subarray(0, 8)], [137, 80, 78, 71, 13, 10, 26, 10], 'a PNG signature');
    const cp = await decodePng(t, cpPng.bytes);
    assert.ok(cp.width >= 256 && cp.width === cp.height, `a square CP picture: ${cp.width}x${cp.height}`);
    assert.ok(cp.differing > cp.width * 2, `the CP has lines: ${JSON.stringify(cp)}`);

    const picture = await saveBy(t, 'Picture');
    assert.equal(picture.name, 'kamiori.png');
    fs.writeFileSync(path.join(SHOTS, `${backend}-picture-download.png`), picture.bytes);
    const pic = await decodePng(t, picture.bytes);
    assert.deepEqual([pic.width, pic.height], [1024, 1024], 'the picture is the export size');
    const share = pic.differing / (pic.width * pic.height);
    assert.ok(share > 0.1 && share < 0.9, `the paper covers part of the picture: ${JSON.stringify(pic)}`);
    // The table is blue-grey and the folded half shows the cream back: a BGRA surface's bytes were swapped.
    assert.ok(pic.corner[2] > pic.corner[0] + 5, `the table's colour: ${JSON.stringify(pic)}`);
    assert.ok(pic.mean[0] > pic.mean[2] + 5, `the cream back's colour: ${JSON.stringify(pic)}`);
    await t.page.waitForFunction(() => /Saved a picture to kamiori\.png/.test(window.kamiori.snapshot().message));
    await shot(t, 'downloads');

    const fresh = await openApp(browser, backend, '&fresh');
    await dropFile(fresh, 'kamiori.json', script.bytes.toString('utf8'));
    await fresh.page.waitForFunction(() => window.kamiori.snapshot().script.steps.length === 1, null, { timeout: 10000 });
    assert.deepEqual((await snapshot(fresh)).script, snap.script, 'the saved script reopens to the same document');
    return t;
  },

  /**
   * Animation downloads a GIF (and APNG by its format button) made in the page, a picture a frame, with a progress
   * window while it runs; the GIF has a frame per moment (the flat sheet, 15 of the one step) at 600x600, from the
   * flat sheet to the folded one.
   */
  async 'animation export: a GIF and an APNG made in the page'(browser, backend) {
    const t = await openApp(browser, backend, '&open=/fixtures/creased.json');
    await fingerDrag(t, new Map(), 1, [0.5, 0.9], [0.5, 0.1], 14);
    assert.equal((await snapshot(t)).script.steps.length, 1, 'one step to animate');
    const gifDone = saveBy(t, 'Animation', [], { timeout: 120000 });
    await t.page.waitForFunction(() => /Exporting the animation/.test(window.kamiori.snapshot().message ?? ''));
    await shot(t, 'animation-export-progress');
    const gif = await gifDone;
    assert.equal(gif.name, 'kamiori.gif');
    assert.equal(gif.bytes.subarray(0, 6).toString('latin1'), 'GIF89a', 'a GIF signature');
    fs.writeFileSync(path.join(SHOTS, `${backend}-animation.gif`), gif.bytes);
    const frames = await decodeGif(t, gif.bytes);
    assert.equal(frames.count, 16, `a frame per moment: ${JSON.stringify(frames)}`);
    assert.deepEqual(frames.size, [600, 600], 'the default size');
    assert.ok(frames.first.differing > 600 * 600 * 0.1, `the sheet is in the first frame: ${JSON.stringify(frames)}`);
    assert.ok(frames.last.differing < frames.first.differing * 0.8, `the last frame is folded: ${JSON.stringify(frames)}`);
    await t.page.waitForFunction(() => /Exported the animation to kamiori\.gif/.test(window.kamiori.snapshot().message));
    const apng = await saveBy(t, 'Animation', ['APNG'], { timeout: 120000 });
    assert.equal(apng.name, 'kamiori.apng');
    assert.deepEqual([...apng.bytes.subarray(0, 8)], [137, 80, 78, 71, 13, 10, 26, 10], 'a PNG signature');
    assert.ok(apng.bytes.includes(Buffer.from('acTL')), 'an animated PNG');
    const first = await decodePng(t, apng.bytes);
    assert.deepEqual([first.width, first.height], [600, 600], 'the APNG is the default size');
    return t;
  },

  /**
   * 3D model downloads the folding as glTF binary, which a browser glTF viewer (three.js's GLTFLoader and
   * WebGLRenderer, npm three) reads and draws: the paper's mesh, the folding's animation, the flat sheet at its
   * start and the folded half, smaller, at its end.
   */
  async 'glTF export: opened and played in three.js'(browser, backend) {
    const t = await openApp(browser, backend, '&open=/fixtures/creased.json');
    await fingerDrag(t, new Map(), 1, [0.5, 0.9], [0.5, 0.1], 14);
    const glb = await saveBy(t, '3D model');
    assert.equal(glb.name, 'kamiori.glb');
    assert.equal(glb.bytes.subarray(0, 4).toString('latin1'), 'glTF', 'a glTF binary');
    const viewer = await t.context.newPage();
    await viewer.goto(`${browser.kamioriBase}/fixtures/gltf-viewer.html`);
    await viewer.waitForFunction(() => window.viewerReady === true, null, { timeout: 30000 });
    const seen = await viewer.evaluate((b64) => window.viewGlb(b64), glb.bytes.toString('base64'));
    await viewer.screenshot({ path: path.join(SHOTS, `${backend}-gltf-three.png`) });
    assert.ok(seen.meshes >= 1 && seen.vertices >= 4, `three.js read the paper: ${JSON.stringify(seen)}`);
    assert.ok(seen.animations >= 1 && seen.duration > 0, `and the folding's animation: ${JSON.stringify(seen)}`);
    assert.ok(seen.start.share > 0.05 && seen.end.share > 0.05, `the paper is drawn: ${JSON.stringify(seen)}`);
    const area = (s) => { const [a, b] = [...s].sort((x, y) => y - x); return a * b; }; // glTF is y-up
    assert.ok(area(seen.end.size) < 0.75 * area(seen.start.size), `folded in half at the end: ${JSON.stringify(seen)}`);
    return t;
  },

  /** A phone in landscape: the panels fit beside a canvas, every button is a 44 px target, a finger folds. */
  async 'phone in landscape: 44 px targets and a one-finger fold'(browser, backend) {
    const device = { viewport: { width: 740, height: 360 }, deviceScaleFactor: 3, isMobile: true };
    const t = await openApp(browser, backend, '&open=/fixtures/creased.json', device);
    await checkLayout(t, device);
    await foldWithAFinger(t, 'phone');
    return t;
  },

  /** A 13-inch tablet in landscape: everything in view at once, 44 px targets, a finger folds. */
  async 'tablet 13 inch: 44 px targets and a one-finger fold'(browser, backend) {
    const device = { viewport: { width: 1376, height: 1032 }, deviceScaleFactor: 2, isMobile: true };
    const t = await openApp(browser, backend, '&open=/fixtures/creased.json', device);
    await checkLayout(t, device);
    const rows = [...await widgetRows(t, 'left'), ...await widgetRows(t, 'right')];
    for (const w of rows.flat()) assert.ok(w.full[3] <= device.viewport.height, `in view: ${JSON.stringify(w)}`);
    await foldWithAFinger(t, 'tablet13');
    return t;
  },

  /**
   * The named-fold palette: tap "Named fold" (the left panel's sixth row), then the squash's icon (the palette's
   * second row, in the middle), draw the spine's ray with the pen and touch the flap with a finger: the
   * preliminary base's first squash, recorded as the named op, every palette button a finger target.
   */
  async 'named fold: a squash from the palette, pen line and finger touch'(browser, backend) {
    const t = await openApp(browser, backend, '&open=/fixtures/preliminary-two-folds.json');
    assert.equal(ops(await snapshot(t)).length, 2, 'the two folds of the fixture');
    // The left panel's buttons, without its scroll bar (as tall as the panel).
    const buttons = async () => (await widgetRows(t, 'left'))
      .map((row) => row.filter((w) => w.full[3] - w.full[1] <= 3 * TARGET_CSS)).filter((row) => row.length);
    const before = (await buttons()).length;
    await tapWidget(t, (await buttons())[5][0]);
    // The tap is seen as the button lifts; the palette is laid out on a later frame.
    for (let i = 0; i < 20 && (await buttons()).length <= before; i++) await frame(t);
    const rows = await buttons();
    // Eleven diagram icons, three to a row: valley, mountain, inside reverse / outside reverse, squash, petal / ...
    const palette = rows.slice(6, 10);
    assert.deepEqual(palette.map((r) => r.length), [3, 3, 3, 2], `the palette's rows: ${JSON.stringify(rows)}`);
    for (const w of palette.flat()) {
      assert.ok(w.full[3] - w.full[1] >= TARGET_CSS - 0.5, `a finger target: ${JSON.stringify(w)}`);
      assert.ok(w.full[2] - w.full[0] >= TARGET_CSS - 0.5, `a finger target: ${JSON.stringify(w)}`);
    }
    await tapWidget(t, palette[1][1]);
    await penStroke(t, [0.5, 0.5], [1.0, 0.0], 10, [0.5, 0.5]);
    assert.match((await snapshot(t)).message ?? '', /Squash: now touch the flap/);
    await fingerDrag(t, new Map(), 1, [0.45, 0.2], [0.45, 0.2], 1);
    const snap = await snapshot(t);
    const squash = ops(snap).at(-1);
    assert.equal(squash.op, 'squash', `the squash was made: ${snap.message} ${JSON.stringify(snap.script)}`);
    assert.equal(snap.script.version, 2);
    near(squash.at[0], 0.45, 0.02, 'the flap touched, x');
    near(squash.at[1], 0.2, 0.02, 'the flap touched, y');
    await shot(t, 'named-squash');
    return t;
  },

  /**
   * An ORIPA crease pattern (.cp, MIT corpus) dropped on the page opens as a flat sheet carrying its creases:
   * per assignment, the document's creases are as long in all as the file's lines (scaled to the sheet).
   */
  async 'files: an ORIPA crease pattern opens with its creases'(browser, backend) {
    const t = await openApp(browser, backend, '&fresh');
    const text = fs.readFileSync(new URL('../../../tests/fixtures/corpus-mit/oe-birdbase.cp', import.meta.url), 'utf8');
    await dropFile(t, 'oe-birdbase.cp', text);
    await t.page.waitForFunction(() => /Opened oe-birdbase\.cp/.test(window.kamiori.snapshot().message ?? ''),
      null, { timeout: 10000 });
    const snap = await snapshot(t);
    const creases = snap.script.paper.creases ?? [];
    const lines = text.trim().split('\n').map((l) => l.trim().split(/\s+/).map(Number));
    const xs = lines.flatMap(([, x0, , x1]) => [x0, x1]);
    const side = Math.max(...xs) - Math.min(...xs);
    const length = ([x0, y0], [x1, y1]) => Math.hypot(x1 - x0, y1 - y0);
    for (const [type, assignment] of [[2, 'M'], [3, 'V']]) {
      const inFile = lines.filter((l) => l[0] === type).reduce((sum, l) => sum + length(l.slice(1, 3), l.slice(3, 5)), 0);
      const inDoc = creases.filter((c) => c.assignment === assignment).reduce((sum, c) => sum + length(c.from, c.to), 0);
      near(inDoc, inFile / side, 1e-6, `total length of the ${assignment} creases`);
    }
    assert.equal(ops(snap).length, 0, 'opened, nothing done yet');
    await frame(t);
    await shot(t, 'cp-import');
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

/**
 * Two fingers down at `at(0)` (two points, CSS px), moved through `at(i)` for i in (0, 1], then lifted. As hands
 * do, the first finger lands first, 40 px left of its place, and slides there before the second lands.
 */
async function twoFingers(t, at, steps = 12) {
  const [a, b] = at(0);
  await touch(t, 'touchStart', new Map([[1, [a[0] - 40, a[1]]]]));
  await frame(t);
  for (const dx of [-25, -10, 0]) {
    await touch(t, 'touchMove', new Map([[1, [a[0] + dx, a[1]]]]));
    await frame(t);
  }
  await touch(t, 'touchStart', new Map([[1, a], [2, b]]));
  await frame(t);
  for (let i = 1; i <= steps; i++) {
    const [na, nb] = at(i / steps);
    await touch(t, 'touchMove', new Map([[1, na], [2, nb]]));
    await frame(t);
  }
  await touch(t, 'touchEnd', new Map());
  await frame(t);
}

/** Smallest finger target, CSS px (the panels' 44 pt buttons at a zoom of 1). */
const TARGET_CSS = 44;

/**
 * The page at `device`'s size: the canvas is drawn at the device's pixel ratio, the panels fit across the page
 * and leave a canvas, every button is a 44 px target, and one out of view below the left panel scrolls into
 * view by a finger's swipe on the panel.
 */
async function checkLayout(t, { viewport: { width, height }, deviceScaleFactor }) {
  const snap = await snapshot(t);
  assert.equal(snap.scale, deviceScaleFactor, 'the canvas has the device pixel ratio');
  assert.deepEqual(snap.camera.viewport_px, [width * deviceScaleFactor, height * deviceScaleFactor]);
  const [[freeLeft], [freeRight]] = snap.camera.free_css;
  assert.ok(freeRight - freeLeft >= width * 0.4, `a canvas beside the panels: ${snap.camera.free_css}`);
  const rows = [...await widgetRows(t, 'left'), ...await widgetRows(t, 'right')];
  assert.ok(rows.flat().length >= 25, `the panels' buttons: ${rows.flat().length}`);
  for (const w of rows.flat()) {
    const [x0, y0, x1, y1] = w.full;
    assert.ok(x0 >= 0 && x1 <= width, `across the page: ${JSON.stringify(w)}`);
    // A scroll area's bar is as tall as the panel and thin: the panel scrolls by a swipe anywhere on it.
    const scrollBar = y1 - y0 > 3 * TARGET_CSS;
    if (!scrollBar) {
      assert.ok(y1 - y0 >= TARGET_CSS - 0.5 && x1 - x0 >= TARGET_CSS - 0.5, `a finger target: ${JSON.stringify(w)}`);
    }
  }
  const left = await widgetRows(t, 'left');
  const last = left.at(-1)[0];
  if (last.full[3] > height) {
    const x = (last.full[0] + last.full[2]) / 2;
    for (let swipe = 0; swipe < 6 && (await widgetRows(t, 'left')).at(-1)[0].full[3] > height; swipe++) {
      await touch(t, 'touchStart', new Map([[1, [x, height - 20]]]));
      for (let i = 1; i <= 8; i++) {
        await touch(t, 'touchMove', new Map([[1, [x, height - 20 - 30 * i]]]));
        await frame(t);
      }
      await touch(t, 'touchEnd', new Map());
      await frame(t);
    }
    await frame(t);
    const after = (await widgetRows(t, 'left')).at(-1)[0];
    assert.ok(after.full[3] <= height + 0.5, `the last button scrolled into view: ${JSON.stringify(after)}`);
    assert.ok(after.rect[3] - after.rect[1] >= TARGET_CSS - 0.5, `and can be tapped whole: ${JSON.stringify(after)}`);
    await shot(t, `layout-${width}x${height}-scrolled`);
  }
}

/** The creased sheet folded in half by one finger on the canvas. */
async function foldWithAFinger(t, name) {
  await fingerDrag(t, new Map(), 1, [0.5, 0.9], [0.5, 0.1], 14);
  const snap = await snapshot(t);
  const fold = ops(snap).at(-1);
  assert.equal(fold.op, 'fold', `the finger folded: ${JSON.stringify(snap.script)}`);
  assert.ok(Math.abs(fold.angle) >= 150, `folded about flat: ${fold.angle}`);
  await frame(t);
  await shot(t, `${name}-fold`);
}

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
      const slug = name.replace(/[^a-z0-9]+/gi, '-');
      fs.writeFileSync(path.join(SHOTS, `${backend}-${slug}-frames.json`), JSON.stringify(s.frame_log));
      // The page's first second (the font atlas, the pipelines' first use) apart.
      const settled = s.frame_log.filter(([at]) => at >= s.first_frame_ms + 1000);
      const w = settled.reduce((a, b) => (b[2] > (a?.[2] ?? -1) ? b : a), null);
      const settledMax = w ? `${w[2].toFixed(1)} (input ${w[3].toFixed(1)}, ui ${w[4].toFixed(1)}, scene ${w[5].toFixed(1)}, `
        + `render ${w[6].toFixed(1)})` : '-';
      console.log(`ok   ${backend} ${name} (${Date.now() - started} ms; first frame ${Math.round(s.first_frame_ms)} ms, `
        + `frame ${s.frame_ms_avg.toFixed(1)} ms avg / ${s.frame_ms_max.toFixed(1)} max, `
        + `${settledMax} max after the first second, ${s.adapter})`);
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
