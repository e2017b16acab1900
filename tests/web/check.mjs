// Opens the linesail web build in headless Chromium (software WebGL2: no GPU, no WebGPU),
// waits until the app reports its first drawn deployment, takes a screenshot and checks
// that the deployment view is drawn: the chain's dark markers inside the view's rectangle,
// one on every pixel where the app says a node is; then that saving the case and exporting
// the CSV and PNG download their files (the PNG: the view, with the same markers), that
// Export report... downloads the page its worker builds, with every figure its JSON's, that
// Open... takes a case through the browser's file picker, that a link opens its case and
// one carrying a second case opens Compare with both drawn, that the runs step in Web
// Workers (a worker's run gives the recorded bits; the Map fills while the page stays live)
// and fall back to stepping between frames where workers cannot start, that nothing on the
// page logged an error, and that the first draw, the Map and the module's size keep their
// budgets.
//
//   node tests/web/check.mjs URL SCREENSHOT.png
//
// Prints one JSON line with the figures and every failed requirement; exits 1 when any
// requirement fails.
import { chromium } from 'playwright-core';
import { PNG } from 'pngjs';
import fs from 'node:fs';
import zlib from 'node:zlib';

const [url, out] = process.argv.slice(2);
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium',
  headless: true,
  args: [
    '--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
    '--disable-background-networking', '--disable-component-update', '--disable-sync',
    '--no-first-run', '--disable-quic',
  ],
});
// The web build's budgets (docs/guide/web.md, "Size and first draw" and "Workers"): the
// first deployment drawn within 3 s of page load (the goal is 1.5 s, which loads here meet
// only some of the time: 1234 to 2126 ms measured), the 99-cell Map complete within 15 s
// of opening it with no task on the page's thread over 100 ms meanwhile (a frame of the app
// included), the module at most 5 MB.
const FIRST_DRAW_BUDGET_MS = 3000;
const MAP_BUDGET_MS = 15000;
const MAP_TASK_BUDGET_MS = 100;
const WASM_BUDGET_BYTES = 5_000_000;
// Where the 1500-wide toolbar lays out its buttons (their centres, px from the left).
const OPEN_CASE_X = 240;
const OPEN_DATA_X = 336;
const SAVE_CASE_X = 435;
const EXPORT_PNG_X = 536;
const EXPORT_CSV_X = 635;
const EXPORT_REPORT_X = 708;
const COPY_LINK_X = 802;
const MAP_X = 1132;
const report = { url, failed: [] };
const require = (ok, what) => { if (!ok) report.failed.push(what); };
// The markers and chain of a single instant: dark navy (13, 26, 102).
const navy = (d, i) => Math.abs(d[i] - 13) < 30 && Math.abs(d[i + 1] - 26) < 30 && Math.abs(d[i + 2] - 102) < 40;
// How many of `points` ([x, y] in the picture) have a navy pixel within r px.
const onTheirPixels = (png, points, r) => points.filter(([px, py]) => {
  for (let dy = -r; dy <= r; dy += 1) {
    for (let dx = -r; dx <= r; dx += 1) {
      const x = Math.floor(px) + dx;
      const y = Math.floor(py) + dy;
      if (x >= 0 && y >= 0 && x < png.width && y < png.height && navy(png.data, 4 * (y * png.width + x))) return true;
    }
  }
  return false;
}).length;
// And every frame the page gets (requestAnimationFrame), from the document's start: [time,
// ms since the frame before], in page time. On SwiftShader the interval is mostly the
// software rasteriser's (in the GPU process), not the page's thread.
// Every main-thread task over 50 ms (the Long Tasks API): [start, ms]. A frame of the app
// that took long, or anything else holding the page's thread, is one.
const recordFrames = () => {
  window.linesailLongTasks = [];
  new PerformanceObserver((list) => {
    for (const e of list.getEntries()) window.linesailLongTasks.push([e.startTime, e.duration]);
  }).observe({ type: 'longtask', buffered: true });
  window.linesailFrames = [];
  let last = performance.now();
  const tick = (t) => { window.linesailFrames.push([t, t - last]); last = t; requestAnimationFrame(tick); };
  requestAnimationFrame(tick);
};
const frameStats = (frames) => {
  const ms = frames.map(([, d]) => d).sort((a, b) => a - b);
  const at = (q) => Math.round(ms[Math.min(ms.length - 1, Math.floor(q * ms.length))] ?? NaN);
  return { frames: ms.length, median_ms: at(0.5), p90_ms: at(0.9), max_ms: Math.round(ms[ms.length - 1] ?? NaN) };
};
const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];
const bits = (name) => JSON.parse(fs.readFileSync(new URL(`../regression/${name}`, import.meta.url)));
try {
  const page = await browser.newPage({ viewport: { width: 1500, height: 900 } });
  await page.addInitScript(recordFrames);
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  const firstDraw = async () => {
    await page.goto(url);
    await page.waitForFunction(
      () => document.title.startsWith('linesail: first deployment drawn') || document.title.startsWith('linesail: failed'),
      null,
      { timeout: 120000 },
    );
    report.title = await page.title();
    return Number((report.title.match(/drawn (\d+) ms/) ?? [])[1]);
  };
  // A time on a shared machine: two reloads are allowed before the budget counts as missed.
  // The cold load and one reload are always measured (a reload finds the modules in the
  // browser's compiled-code cache, so it is the warm figure; the report keeps the cold one
  // first).
  report.first_draw_ms = [];
  while (report.first_draw_ms.length < 2
    || (report.first_draw_ms.length < 3 && !report.first_draw_ms.some((ms) => ms <= FIRST_DRAW_BUDGET_MS))) {
    report.first_draw_ms.push(await firstDraw());
  }
  require(report.title.startsWith('linesail: first deployment drawn'), `the app did not draw: ${report.title}`);
  // The summary's "run took ... ms": the run's wall time, which the page's clock measures.
  report.run_ms = Number(await page.evaluate(() => document.body.dataset.runMs));
  require(report.run_ms > 0, `the summary says the run took ${report.run_ms} ms`);
  require(report.first_draw_ms.some((ms) => ms <= FIRST_DRAW_BUDGET_MS),
    `first draw ${report.first_draw_ms.join(' then ')} ms, over the ${FIRST_DRAW_BUDGET_MS} ms budget`);
  // The runs step in the page's workers; the first run's checks and probe come after it.
  report.workers = await page.evaluate(() => window.linesailPool.size());
  require(report.workers >= 1, `the page has ${report.workers} workers`);
  await page.waitForFunction(() => document.body.dataset.checksMs !== undefined, null, { timeout: 120000 });
  report.checks_in_ms = Number(await page.evaluate(() => document.body.dataset.checksMs));
  report.stepper_notice = await page.evaluate(() => document.body.dataset.stepperNotice ?? null);
  require(report.stepper_notice === null, `the app fell back: ${report.stepper_notice}`);
  report.wasm_bytes = await page.evaluate(() =>
    performance.getEntriesByType('resource').filter((e) => e.name.endsWith('/linesail_bg.wasm')).map((e) => e.encodedBodySize || e.decodedBodySize)[0]);
  require(report.wasm_bytes > 0 && report.wasm_bytes <= WASM_BUDGET_BYTES,
    `wasm ${report.wasm_bytes} bytes, over the ${WASM_BUDGET_BYTES} budget`);
  // What a server that compresses sends: the module gzipped at level 9.
  const wasmUrl = await page.evaluate(() =>
    performance.getEntriesByType('resource').map((e) => e.name).find((n) => n.endsWith('/linesail_bg.wasm')));
  report.wasm_gzip_bytes = zlib.gzipSync(Buffer.from(await (await fetch(wasmUrl)).arrayBuffer()), { level: 9 }).length;
  // Where the app says its view is and its nodes are drawn, CSS px (= screenshot px here).
  const where = await page.evaluate(() => ({
    rect: document.body.dataset.viewRect, nodes: document.body.dataset.nodePixels,
  }));
  const [vx, vy, vw, vh] = (where.rect ?? '').split(',').map(Number);
  const nodes = (where.nodes ?? '').split(' ').filter((p) => p).map((p) => p.split(',').map(Number));
  report.view_rect = [vx, vy, vw, vh];
  report.nodes = nodes.length;
  require(vw > 300 && vh > 300 && nodes.length >= 30, `view ${where.rect}, ${nodes.length} nodes reported`);
  await page.waitForTimeout(300);
  await page.screenshot({ path: out });
  const png = PNG.sync.read(fs.readFileSync(out));
  let inside = 0;
  let white = 0;
  for (let y = Math.ceil(vy); y < Math.floor(vy + vh); y += 1) {
    for (let x = Math.ceil(vx); x < Math.floor(vx + vw); x += 1) {
      const i = 4 * (y * png.width + x);
      if (navy(png.data, i)) inside += 1;
      if (png.data[i] > 250 && png.data[i + 1] > 250 && png.data[i + 2] > 250) white += 1;
    }
  }
  report.marker_pixels_in_view = inside;
  report.view_white_fraction = white / (vw * vh);
  report.nodes_on_their_pixels = onTheirPixels(png, nodes, 2);
  require(report.view_white_fraction > 0.5, `the view is not the white page: ${report.view_white_fraction}`);
  require(inside > 300, `${inside} marker pixels inside the view`);
  require(report.nodes_on_their_pixels === nodes.length,
    `${report.nodes_on_their_pixels} of ${nodes.length} nodes have a marker on their pixels`);
  // The toolbar's Save case as... and Export CSV... download their files. (egui draws on a
  // canvas: the buttons are found by where the 1500-wide toolbar lays them out. Each click
  // holds the button for 120 ms: egui counts a click only when press and release land in
  // different frames.)
  const downloaded = async (x, y) => {
    const [d] = await Promise.all([page.waitForEvent('download', { timeout: 20000 }), page.mouse.click(x, y, { delay: 120 })]);
    return { name: d.suggestedFilename(), text: fs.readFileSync(await d.path(), 'utf8') };
  };
  const ron = await downloaded(SAVE_CASE_X, 12);
  report.case_download = ron.name;
  // A run in a worker gives the web's recorded bits (tests/regression/bits_wasm.json; the
  // ground test's are the native build's too): the case the app saved, and the ground test,
  // run as the worker stepper runs them, streamed as flat records and read back.
  const digestOf = (msg) => page.evaluate((m) => new Promise((resolve, reject) => {
    const w = new Worker('./linesail_worker_loader.js');
    w.onmessage = (e) => {
      if (e.data.ready) { w.postMessage(m); return; }
      w.terminate();
      if (e.data.digest) resolve(e.data.digest); else reject(new Error(e.data.error));
    };
    w.onerror = (e) => { w.terminate(); reject(new Error(String(e.message || e))); };
  }), msg);
  report.worker_bits = {
    f111: await digestOf({ job: 'digest', case: ron.text }),
    ground: await digestOf({ job: 'digest', builtin: 'ground' }),
  };
  const [web, native] = [bits('bits_wasm.json'), bits('bits.json')];
  require(report.worker_bits.f111 === web.f111, `a worker's F-111 run gave ${report.worker_bits.f111}, the web's bits are ${web.f111}`);
  require(report.worker_bits.ground === web.ground && web.ground === native.ground,
    `a worker's ground run gave ${report.worker_bits.ground}, the native bits are ${native.ground}`);
  const csv = await downloaded(EXPORT_CSV_X, 12);
  report.csv_download = csv.name;
  const [pngDownload] = await Promise.all([page.waitForEvent('download', { timeout: 20000 }), page.mouse.click(EXPORT_PNG_X, 12, { delay: 120 })]);
  const picture = PNG.sync.read(fs.readFileSync(await pngDownload.path()));
  report.png_download = `${pngDownload.suggestedFilename()} ${picture.width}x${picture.height}`;
  require(ron.name === 'linesail_case.ron' && ron.text.startsWith('Case(') && ron.text.includes('F-111'),
    `case download ${ron.name}`);
  require(csv.name === 'linesail_history.csv' && csv.text.startsWith('t_s,'), `CSV download ${csv.name}`);
  require(pngDownload.suggestedFilename() === 'linesail_view.png', `PNG download ${pngDownload.suggestedFilename()}`);
  // The PNG is the view cropped from the page: its size, and the nodes' markers where they
  // were on the page, moved by the view's corner.
  require(Math.abs(picture.width - vw) <= 2 && Math.abs(picture.height - vh) <= 2,
    `PNG ${picture.width}x${picture.height}, the view is ${vw}x${vh}`);
  report.png_nodes_on_their_pixels = onTheirPixels(picture, nodes.map(([x, y]) => [x - vx, y - vy]), 2);
  require(report.png_nodes_on_their_pixels === nodes.length,
    `${report.png_nodes_on_their_pixels} of ${nodes.length} nodes on their pixels in the PNG`);

  // Open data... takes the ground-test data file through the picker.
  const [dataChooser] = await Promise.all([page.waitForEvent('filechooser', { timeout: 20000 }), page.mouse.click(OPEN_DATA_X, 12, { delay: 120 })]);
  await dataChooser.setFiles(new URL('../data/ground_test.csv', import.meta.url).pathname);
  await page.waitForFunction(() => document.body.dataset.dataFile === 'ground_test.csv', null, { timeout: 20000 });
  report.data_opened = await page.evaluate(() => document.body.dataset.dataFile);
  // A data file dropped on the page is read too: a bad one is refused with its place.
  await page.evaluate(() => {
    const dt = new DataTransfer();
    dt.items.add(new File(['t_s,x_ft,y_ft\n0.1,1,2\n0.2,1,oops\n'], 'bad.csv', { type: 'text/csv' }));
    const canvas = document.querySelector('canvas');
    for (const type of ['dragenter', 'dragover', 'drop']) {
      canvas.dispatchEvent(new DragEvent(type, { dataTransfer: dt, bubbles: true, cancelable: true }));
    }
  });
  await page.waitForFunction(() => (document.body.dataset.dataError ?? '').startsWith('bad.csv:3: column `y_ft`'), null, { timeout: 20000 });
  report.dropped_bad_data = await page.evaluate(() => document.body.dataset.dataError);

  // Export report... builds the page in the worker module and downloads
  // it: the case shown, its checks rerun in the worker, the data file opened above; every
  // figure cell carries exactly the value its pointer names in the page's embedded JSON.
  const started = Date.now();
  const [reportDownload] = await Promise.all([
    page.waitForEvent('download', { timeout: 180000 }),
    page.mouse.click(EXPORT_REPORT_X, 12, { delay: 120 }),
  ]);
  report.report_ms = Date.now() - started;
  const html = fs.readFileSync(await reportDownload.path(), 'utf8');
  // Kept beside the screenshot, for CI to hold against the command line's.
  fs.writeFileSync(`${out}.report.html`, html);
  report.report_download = `${reportDownload.suggestedFilename()} ${html.length} bytes`;
  require(reportDownload.suggestedFilename() === 'linesail_report.html', `report download ${reportDownload.suggestedFilename()}`);
  const embedded = html.match(/<script type="application\/json" id="linesail-data">(.*?)<\/script>/s);
  require(embedded, 'the report embeds its JSON');
  if (embedded) {
    const data = JSON.parse(embedded[1]);
    const at = (pointer) => pointer.split('/').slice(1).reduce((v, k) => (v == null ? undefined : v[k]), data);
    const cells = [...html.matchAll(/data-json="([^"]+)" data-value="([^"]+)"/g)];
    const wrong = cells.filter(([, pointer, value]) => {
      const v = at(pointer);
      return v === undefined || (v === null ? value !== 'null' : String(v) !== value && Number(value) !== v);
    });
    report.report_cells = cells.length;
    require(cells.length > 150 && wrong.length === 0,
      `report: ${cells.length} figure cells, ${wrong.length} wrong (${wrong.slice(0, 3).map((w) => w[1]).join(', ')})`);
    require(data.run && data.run.case === 'F-111 release, Mach 1.28, 20 deg' && data.run.measured && data.rounding_probe,
      'the report is of the case shown, with its data and its checks');
    require(html.includes('<h2 id="measured">Against measured data: ground_test.csv</h2>'), 'the report sets the run against the data');
    // The worker's module, beside the main one's.
    report.worker_wasm_bytes = (await (await fetch(new URL('linesail_worker_bg.wasm', url))).arrayBuffer()).byteLength;
  }

  // Open... takes a case through the browser's file picker: the saved case, renamed.
  const renamed = ron.text.replace(/name: "[^"]*"/, 'name: "opened through the picker"');
  const picked = `${out}.case.ron`;
  fs.writeFileSync(picked, renamed);
  const [chooser] = await Promise.all([page.waitForEvent('filechooser', { timeout: 20000 }), page.mouse.click(OPEN_CASE_X, 12, { delay: 120 })]);
  await chooser.setFiles(picked);
  await page.waitForFunction(() => document.title === 'linesail: opened through the picker', null, { timeout: 20000 });
  report.opened = await page.title();

  // A link opens its case: the case in the address's fragment (RON, raw deflate, base64url;
  // a partial case takes the defaults). A fresh page, since a new fragment alone does not
  // reload one.
  const linked = 'Case(name: "Linked F-111 at 12 deg", flight: (aoa_deg: 12.0))';
  const payload = zlib.deflateRawSync(Buffer.from(linked), { level: 9 }).toString('base64url');
  const opened = async (address) => {
    await page.goto('about:blank');
    await page.goto(address);
    await page.waitForFunction(
      () => document.title.startsWith('linesail: first deployment drawn') || document.title.startsWith('linesail: failed'),
      null,
      { timeout: 120000 },
    );
    return page.evaluate(() => ({ name: document.body.dataset.linkCase, error: document.body.dataset.linkError, title: document.title }));
  };
  const good = await opened(`${url}#case=${payload}`);
  report.link_case = good.name;
  require(good.name === 'Linked F-111 at 12 deg' && good.title.startsWith('linesail: first deployment drawn'),
    `the link opened ${JSON.stringify(good)}`);
  // Copy link writes the case shown, whole, into the address: it reads back as that case.
  await page.mouse.click(COPY_LINK_X, 12, { delay: 120 });
  await page.waitForFunction((p) => window.location.hash !== `#case=${p}`, payload, { timeout: 20000 });
  const copied = await page.evaluate(() => window.location.hash);
  report.copied_link_chars = copied.length;
  const copiedRon = zlib.inflateRawSync(Buffer.from(copied.replace('#case=', ''), 'base64url')).toString();
  require(copiedRon.includes('name:"Linked F-111 at 12 deg"') && copiedRon.includes('aoa_deg:12.0'),
    `Copy link wrote ${copiedRon.slice(0, 120)}`);
  // A link carrying a second case opens Compare: the second case's view is drawn under
  // the first, its nodes on the pixels the app reports for it.
  const compared = 'Case(name: "Compared F-111 at 5 deg", flight: (aoa_deg: 5.0))';
  const comparedPayload = zlib.deflateRawSync(Buffer.from(compared), { level: 9 }).toString('base64url');
  const both = await opened(`${url}#case=${payload}&compare=${comparedPayload}`);
  await page.waitForFunction(() => document.body.dataset.comparePixels !== undefined, null, { timeout: 120000 });
  const compareDrawn = await page.evaluate(() => performance.now());
  const cmp = await page.evaluate(() => ({
    name: document.body.dataset.compareCase,
    pixels: document.body.dataset.comparePixels,
    view: document.body.dataset.compareFirstRect,
  }));
  report.compare_case = cmp.name;
  // The page's frames while Compare's runs step in the workers: from the page's load until
  // the compared view is drawn.
  const compareWindow = await page.evaluate((to) => {
    const from = 0;
    return {
      frames: window.linesailFrames.filter(([t]) => t > from && t < to),
      tasks: window.linesailLongTasks.filter(([t]) => t > from && t < to).map(([, d]) => Math.round(d)),
    };
  }, compareDrawn);
  report.compare_ms = Math.round(compareDrawn);
  report.compare_frames = frameStats(compareWindow.frames);
  report.compare_long_tasks_ms = compareWindow.tasks;
  require(both.name === 'Linked F-111 at 12 deg' && cmp.name === 'Compared F-111 at 5 deg',
    `the compare link opened ${JSON.stringify({ both, name: cmp.name })}`);
  const cmpPoints = cmp.pixels.split(' ').filter((p) => p).map((p) => p.split(',').map(Number));
  const [, cmpTop, , cmpHeight] = cmp.view.split(',').map(Number);
  const cmpShot = PNG.sync.read(await page.screenshot());
  const cmpOn = onTheirPixels(cmpShot, cmpPoints, 3);
  report.compare_nodes = `${cmpOn} of ${cmpPoints.length}`;
  require(cmpPoints.length > 10 && cmpOn === cmpPoints.length,
    `the compared view's nodes: ${cmpOn} of ${cmpPoints.length} on their pixels`);
  report.compare_view = { first: cmp.view, top_node_y: Math.min(...cmpPoints.map(([, y]) => y)) };
  require(cmpPoints.every(([, y]) => y > cmpTop + cmpHeight), 'the compared view lies under the first');
  // A bad link opens the default case and says why.
  const bad = await opened(`${url}#case=not-a-case!`);
  report.bad_link_error = bad.error;
  require((bad.error ?? '').includes('base64url') && bad.title.startsWith('linesail: first deployment drawn'),
    `a bad link gave ${JSON.stringify(bad)}`);
  // The Map: opened from the toolbar on the default case, its 99 cells computed in the
  // workers while the page draws. (Last: the app keeps the pane open in its settings.)
  const mapOpened = await page.evaluate(() => performance.now());
  await page.mouse.click(MAP_X, 12, { delay: 120 });
  await page.waitForFunction(() => {
    const [done, all] = (document.body.dataset.mapCells ?? '0/0').split('/').map(Number);
    return all > 0 && done === all;
  }, null, { timeout: 120000 });
  const mapDone = await page.evaluate(() => performance.now());
  report.map_ms = Math.round(mapDone - mapOpened);
  report.map_cells = await page.evaluate(() => document.body.dataset.mapCells);
  const during = ([a, b]) => ({
    frames: window.linesailFrames.filter(([t]) => t > a && t < b),
    tasks: window.linesailLongTasks.filter(([t]) => t > a && t < b).map(([, d]) => Math.round(d)),
  });
  const mapWindow = await page.evaluate(during, [mapOpened, mapDone]);
  report.map_frames = frameStats(mapWindow.frames);
  report.map_long_tasks_ms = mapWindow.tasks;
  require(report.map_cells === '99/99' && report.map_ms <= MAP_BUDGET_MS,
    `the Map: ${report.map_cells} cells in ${report.map_ms} ms, the budget ${MAP_BUDGET_MS} ms`);
  require(mapWindow.tasks.every((d) => d <= MAP_TASK_BUDGET_MS),
    `tasks on the page's thread during the Map: ${mapWindow.tasks.join(', ')} ms, the budget ${MAP_TASK_BUDGET_MS} ms`);
  // The same page drawing with nothing to compute, for comparison: the timeline playing.
  await page.mouse.click(vx + vw / 2, vy + vh / 2);
  await page.keyboard.press('Space');
  const playFrom = await page.evaluate(() => performance.now());
  await page.waitForTimeout(3000);
  await page.keyboard.press('Space');
  report.playing_frames = frameStats(await page.evaluate(([a]) => window.linesailFrames.filter(([t]) => t > a), [playFrom]));
  report.errors = errors;
  require(errors.length === 0, `page or console errors: ${errors.join(' | ')}`);

  // Where workers cannot start, the app steps between frames and says so: a page without
  // the Worker constructor, and one whose worker module does not load.
  const fallback = async (how, setup) => {
    const context = await browser.newContext({ viewport: { width: 1500, height: 900 } });
    const p = await context.newPage();
    await setup(p);
    await p.goto(url);
    await p.waitForFunction(
      () => document.title.startsWith('linesail: first deployment drawn') || document.title.startsWith('linesail: failed'),
      null,
      { timeout: 120000 },
    );
    await p.waitForFunction(() => document.body.dataset.stepperNotice !== undefined, null, { timeout: 20000 });
    const got = await p.evaluate(() => ({ title: document.title, notice: document.body.dataset.stepperNotice }));
    await context.close();
    require(got.title.startsWith('linesail: first deployment drawn'), `${how}: ${got.title}`);
    return got;
  };
  const noWorker = await fallback('no Worker', (p) => p.addInitScript(() => { delete window.Worker; }));
  report.fallback_no_worker = noWorker;
  require(noWorker.notice.startsWith('this page cannot start Web Workers: the simulation steps on the page between frames'),
    `without Worker the app said: ${noWorker.notice}`);
  const noModule = await fallback('no worker module', (p) => p.route('**/linesail_worker_loader.js', (r) => r.abort()));
  report.fallback_no_module = noModule;
  require(noModule.notice.startsWith('the worker module did not load: the simulation steps on the page between frames'),
    `without the worker's module the app said: ${noModule.notice}`);
} catch (e) {
  report.failed.push(String(e));
} finally {
  await browser.close();
}
console.log(JSON.stringify(report));
process.exit(report.failed.length === 0 ? 0 : 1);
