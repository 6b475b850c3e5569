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
    const [root, rel] = p.startsWith('/fixtures/') ? [FIXTURES, p.slice('/fixtures/'.length)] : [SITE, p.slice(1)];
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

/** One page of the app in a fresh browser context (fresh localStorage), with touch, at a tablet's size. */
export async function openApp(browser, backend, query = '', viewport = { width: 1280, height: 800 }) {
  const context = await browser.newContext({ hasTouch: true, viewport, deviceScaleFactor: 1 });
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
