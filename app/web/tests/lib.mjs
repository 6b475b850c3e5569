// The tests' tools: a static server for the built site and the fixtures, the browser's flags, touches and pens.
import http from 'node:http';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const HERE = path.dirname(fileURLToPath(import.meta.url));
const REPO = path.resolve(HERE, '../../..');
/** The built site: `app/web/build.sh` writes it to $CARGO_TARGET_DIR/web. */
export const SITE = process.env.KAMIORI_WEB_DIR
  || path.resolve(REPO, process.env.CARGO_TARGET_DIR || 'target', 'web');
const FIXTURES = path.join(HERE, 'fixtures');
const THREE = path.join(HERE, 'node_modules', 'three');

/** Debian's Chromium, headless, with WebGL2 (ANGLE on SwiftShader) and WebGPU (Dawn on SwiftShader's Vulkan). */
export const FLAGS = [
  '--headless', '--no-sandbox', '--no-first-run', '--disable-background-networking', '--disable-component-update',
  '--disable-sync', '--disable-quic', '--use-angle=swiftshader', '--use-vulkan=swiftshader',
  '--enable-unsafe-swiftshader', '--enable-unsafe-webgpu', '--enable-features=Vulkan',
];

const TYPES = {
  '.html': 'text/html', '.js': 'text/javascript', '.wasm': 'application/wasm', '.json': 'application/json',
  '.fold': 'application/json', '.webmanifest': 'application/manifest+json', '.png': 'image/png',
};

/** Serves the site at / and the fixtures at /fixtures/ on 127.0.0.1 (a free port). */
export function startServer() {
  const server = http.createServer((req, res) => {
    const p = decodeURIComponent(new URL(req.url, 'http://x').pathname);
    // The app's site, the tests' fixtures, and three.js (npm) for the glTF viewer fixture.
    const [root, rel] = p.startsWith('/fixtures/') ? [FIXTURES, p.slice('/fixtures/'.length)]
      : p.startsWith('/three/') ? [THREE, p.slice('/three/'.length)] : [SITE, p.slice(1)];
    const file = path.resolve(root, rel || 'index.html');
    if (!file.startsWith(root) || !fs.existsSync(file) || fs.statSync(file).isDirectory()) {
      res.writeHead(404).end('not found');
      return;
    }
    res.writeHead(200, { 'content-type': TYPES[path.extname(file)] || 'application/octet-stream' });
    fs.createReadStream(file).pipe(res);
  });
  return new Promise((resolve) => {
    server.listen(0, '127.0.0.1', () => {
      resolve({ url: `http://127.0.0.1:${server.address().port}`, close: () => server.close() });
    });
  });
}

/**
 * One page of the app in a fresh browser context (fresh localStorage), with touch, at a tablet's size unless
 * `device` says otherwise (Playwright's viewport, deviceScaleFactor, isMobile).
 */
export async function openApp(browser, backend, query = '', device = {}) {
  const context = await browser.newContext({
    hasTouch: true, viewport: { width: 1280, height: 800 }, deviceScaleFactor: 1, acceptDownloads: true, ...device,
  });
  if ((device.deviceScaleFactor ?? 1) !== 1) {
    // Headless Chromium's ResizeObserver measures the device-pixel box without the emulated pixel ratio, so
    // the canvas would stay at CSS size: winit then measures as on Safari (CSS size times devicePixelRatio).
    await context.addInitScript(() => { delete ResizeObserverEntry.prototype.devicePixelContentBoxSize; });
  }
  const page = await context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(e.message));
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text().slice(0, 2000)); });
  const t = { context, page, errors, backend, cdp: await context.newCDPSession(page) };
  await page.goto(`${browser.kamioriBase}/?backend=${backend}${query}`);
  await waitReady(t);
  return t;
}

/** Waits until the app has drawn a frame (and says why not when it never does). */
export async function waitReady(t) {
  let shown;
  try {
    shown = await t.page.waitForFunction(() => document.getElementById('kamiori-error')?.textContent
      || (typeof window.kamiori?.snapshot === 'function' && window.kamiori.snapshot().frames >= 1), null,
    { timeout: 90000 });
  } catch (e) {
    throw new Error(`the app drew no frame: ${t.errors.join(' | ') || e.message}`);
  }
  const error = await shown.jsonValue();
  if (typeof error === 'string') throw new Error(`the page says: ${error}`);
}

export const snapshot = (t) => t.page.evaluate(() => window.kamiori.snapshot());

/** A world point's position on the page (CSS px), in the view as it is now. */
export const toScreen = (t, [x, y, z = 0]) => t.page.evaluate(([x, y, z]) => window.kamiori.toScreen(x, y, z), [x, y, z]);

/** Lets the app draw: two animation frames. */
export const frame = (t) => t.page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));

/** Sends one touch event with every finger down now: `fingers` maps an id to [x, y] in CSS px. */
export async function touch(t, type, fingers) {
  const touchPoints = [...fingers].map(([id, [x, y]]) => ({ id, x, y, radiusX: 6, radiusY: 6, force: 1 }));
  await t.cdp.send('Input.dispatchTouchEvent', { type, touchPoints });
}

/** Lifts the fingers not in `fingers` (DevTools releases the points missing from the next event). */
export async function lift(t, fingers) {
  if (fingers.size) await touch(t, 'touchMove', fingers);
  else await touch(t, 'touchEnd', fingers);
  await frame(t);
}

const lerp = (a, b, s) => a.map((v, i) => v + (b[i] - v) * s);

/**
 * Drags finger `id` from world point `from` to `to` in `steps` moves, projecting each through the view as it is
 * then (a fold may tilt it). `fingers` holds the other fingers down; the finger is left down unless `lift`.
 */
export async function fingerDrag(t, fingers, id, from, to, steps, { down = true, up = true, during } = {}) {
  if (down) {
    fingers.set(id, await toScreen(t, from));
    await touch(t, 'touchStart', fingers);
    await frame(t);
  }
  for (let i = 1; i <= steps; i++) {
    if (during) await during(i, fingers);
    fingers.set(id, await toScreen(t, lerp(from, to, i / steps)));
    await touch(t, 'touchMove', fingers);
    await frame(t);
  }
  if (up) {
    fingers.delete(id);
    await lift(t, fingers);
  }
}

/** A pen stroke (DevTools mouse events with pointerType pen) from world `from` to `to`, pressure ramping. */
export async function penStroke(t, from, to, steps, [p0, p1], tilt = [0, 0]) {
  const send = (type, [x, y], force, extra = {}) => t.cdp.send('Input.dispatchMouseEvent', {
    type, x, y, button: 'left', buttons: type === 'mouseReleased' ? 0 : 1, clickCount: 1, pointerType: 'pen',
    force, tiltX: tilt[0], tiltY: tilt[1], ...extra,
  });
  await send('mouseMoved', await toScreen(t, from), 0, { button: 'none', buttons: 0 });
  await send('mousePressed', await toScreen(t, from), p0);
  await frame(t);
  for (let i = 1; i <= steps; i++) {
    await send('mouseMoved', await toScreen(t, lerp(from, to, i / steps)), p0 + (p1 - p0) * (i / steps));
    await frame(t);
  }
  await send('mouseReleased', await toScreen(t, to), 0);
  await frame(t);
}

/** Every op of the document's script, in order. */
export const ops = (snap) => snap.script.steps.flatMap((s) => s.ops);

/**
 * The widgets that take a tap, as the last frame laid them out, in rows (top to bottom, each row left to right):
 * `where` is 'left' or 'right' (the side panels), or an egui layer order ('Middle' for windows).
 */
export async function widgetRows(t, where) {
  const snap = await snapshot(t);
  const [[freeLeft], [freeRight]] = snap.camera.free_css;
  const pick = {
    left: (w) => w.order === 'Background' && w.full[2] <= freeLeft + 1,
    right: (w) => w.order === 'Background' && w.full[0] >= freeRight - 1,
  }[where] ?? ((w) => w.order === where);
  let widgets = snap.widgets.filter(pick);
  if (where === 'right') widgets = rightPanelOnPage(snap, widgets);
  const rows = [];
  for (const w of widgets.sort((a, b) => a.full[1] - b.full[1] || a.full[0] - b.full[0])) {
    const row = rows.at(-1);
    if (row && Math.abs(row[0].full[1] - w.full[1]) < 4) row.push(w);
    else rows.push([w]);
  }
  return rows;
}

/**
 * egui 0.37 records the right panel's widgets as laid out against its default 10000-point-wide screen (they
 * are drawn and hit where they belong): move them back by the panel's right edge, which lies on the page's,
 * the panel's margin (the left panel's, from its widgets' left edge) beyond its widgets.
 */
function rightPanelOnPage(snap, widgets) {
  const width = snap.camera.viewport_px[0] / snap.scale;
  const margin = Math.min(...snap.widgets.filter((w) => w.order === 'Background').map((w) => w.full[0]));
  const right = Math.max(...widgets.map((w) => w.full[2]));
  const dx = width - margin - right;
  const move = (r) => [r[0] + dx, r[1], r[2] + dx, r[3]];
  return widgets.map((w) => ({ ...w, rect: move(w.rect), full: move(w.full) }));
}

/** The centre of a widget's tappable part. */
export const centre = (w) => [(w.rect[0] + w.rect[2]) / 2, (w.rect[1] + w.rect[3]) / 2];

/** Taps a widget with a finger and lets the app draw. */
export async function tapWidget(t, w) {
  await t.page.touchscreen.tap(...centre(w));
  await frame(t);
}

/** The right panel's file buttons by name (its first three rows: New Open / Save FOLD / CP Picture). */
export async function fileButton(t, name) {
  const names = [['New', 'Open'], ['Save', 'FOLD'], ['CP', 'Picture'], ['Diagram', 'Diagrams'], ['3D model', 'Animation']];
  const rows = await widgetRows(t, 'right');
  const r = names.findIndex((row) => row.includes(name));
  const w = rows[r]?.[names[r].indexOf(name)];
  if (!w) throw new Error(`no "${name}" button in the right panel: ${JSON.stringify(rows)}`);
  return w;
}

/**
 * Saves by a file button: taps it, taps the file window's formats (`choose`, e.g. ['PNG']) and OK, and returns
 * the download's name and bytes.
 */
/** Where a format's button stands in its row (CP: SVG PNG; animation: GIF APNG). */
const FORMAT_COLUMN = { SVG: 0, PNG: 1, GIF: 0, APNG: 1 };

export async function saveBy(t, name, choose = [], { timeout = 30000 } = {}) {
  // The file window's rows run down from its close button, a few px apart; the message bar (its layer too)
  // lies far below, at the bottom of the page.
  const windowRows = async () => {
    const rows = await widgetRows(t, 'Middle');
    const end = rows.findIndex((row, i) => i > 0 && row[0].full[1] - rows[i - 1][0].full[3] > 40);
    return end < 0 ? rows : rows.slice(0, end);
  };
  await tapWidget(t, await fileButton(t, name));
  await frame(t);
  for (const label of choose) {
    // The window's rows: the close button, the name field, the formats (SVG PNG, GIF APNG...), OK Cancel.
    const rows = await windowRows();
    await tapWidget(t, rows.at(-2)[FORMAT_COLUMN[label]]);
  }
  const rows = await windowRows();
  const ok = rows.at(-1)?.[0];
  if (!ok) throw new Error(`no file window after "${name}"`);
  const download = t.page.waitForEvent('download', { timeout });
  await tapWidget(t, ok);
  const d = await download.catch(async (e) => {
    throw new Error(`no download after "${name}" ${choose}: the app says ${(await snapshot(t)).message}; ${e.message}`);
  });
  const file = await d.path();
  return { name: d.suggestedFilename(), bytes: fs.readFileSync(file) };
}

/**
 * Decodes a PNG in the page. Gives its size, the top-left pixel (the background), how many pixels differ from it
 * by more than 40 in a channel, and their mean colour.
 */
export async function decodePng(t, bytes) {
  return t.page.evaluate(async (b64) => {
    const data = Uint8Array.from(atob(b64), (c) => c.charCodeAt(0));
    const bitmap = await createImageBitmap(new Blob([data], { type: 'image/png' }));
    const canvas = new OffscreenCanvas(bitmap.width, bitmap.height);
    const ctx = canvas.getContext('2d');
    ctx.drawImage(bitmap, 0, 0);
    const px = ctx.getImageData(0, 0, bitmap.width, bitmap.height).data;
    const corner = [px[0], px[1], px[2], px[3]];
    let differing = 0;
    const sum = [0, 0, 0];
    for (let i = 0; i < px.length; i += 4) {
      if (Math.max(...[0, 1, 2].map((c) => Math.abs(px[i + c] - corner[c]))) > 40) {
        differing++;
        for (let c = 0; c < 3; c++) sum[c] += px[i + c];
      }
    }
    const mean = sum.map((v) => Math.round(v / Math.max(differing, 1)));
    return { width: bitmap.width, height: bitmap.height, corner, differing, mean };
  }, Buffer.from(bytes).toString('base64'));
}

/**
 * Decodes a GIF in the page (WebCodecs' ImageDecoder): its frame count and size, and for its first and last
 * frames how many pixels differ from the top-left one by more than 40 in a channel.
 */
export async function decodeGif(t, bytes) {
  return t.page.evaluate(async (b64) => {
    const data = Uint8Array.from(atob(b64), (c) => c.charCodeAt(0));
    const decoder = new ImageDecoder({ data, type: 'image/gif' });
    await decoder.tracks.ready;
    const count = decoder.tracks.selectedTrack.frameCount;
    const look = async (frameIndex) => {
      const { image } = await decoder.decode({ frameIndex });
      const canvas = new OffscreenCanvas(image.displayWidth, image.displayHeight);
      const ctx = canvas.getContext('2d');
      ctx.drawImage(image, 0, 0);
      const px = ctx.getImageData(0, 0, canvas.width, canvas.height).data;
      let differing = 0;
      for (let i = 0; i < px.length; i += 4) {
        if ([0, 1, 2].some((c) => Math.abs(px[i + c] - px[c]) > 40)) differing++;
      }
      const size = [image.displayWidth, image.displayHeight];
      image.close();
      return { size, differing };
    };
    const first = await look(0);
    const last = await look(count - 1);
    return { count, size: first.size, first, last };
  }, Buffer.from(bytes).toString('base64'));
}

/** Drops a file on the page, as a user drags one in. */
export async function dropFile(t, name, text) {
  await t.page.evaluate(([name, text]) => {
    const dt = new DataTransfer();
    dt.items.add(new File([text], name, { type: 'application/json' }));
    document.dispatchEvent(new DragEvent('drop', { dataTransfer: dt, bubbles: true, cancelable: true }));
  }, [name, text]);
}
