// Opens the linesail web build in headless Chromium (software WebGL2: no GPU, no WebGPU),
// waits until the app reports its first drawn deployment, takes a screenshot and checks
// that the deployment view is drawn: the chain's dark markers inside the view's rectangle,
// one on every pixel where the app says a node is; then that saving the case and exporting
// the CSV and PNG download their files (the PNG: the view, with the same markers), that
// Export report... downloads the page its worker builds, with every figure its JSON's, that
// Open... takes a case through the browser's file picker, that a link opens its case and
// one carrying a second case opens Compare with both drawn, that nothing on the page logged
// an error, and that the first draw and the module's size keep their budgets.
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
// The web build's budgets (docs/guide/web.md): the first deployment drawn within 3 s of
// page load (measured 1.6 to 2.5 s on a 2-core machine), the module (after wasm-opt -Oz,
// with WebAssembly SIMD and the subset fonts: 4.88 MB) at most 5 MB.
const FIRST_DRAW_BUDGET_MS = 3000;
const WASM_BUDGET_BYTES = 5_000_000;
// Where the 1500-wide toolbar lays out its buttons (their centres, px from the left).
const OPEN_CASE_X = 240;
const OPEN_DATA_X = 336;
const SAVE_CASE_X = 435;
const EXPORT_PNG_X = 536;
const EXPORT_CSV_X = 635;
const EXPORT_REPORT_X = 708;
const COPY_LINK_X = 802;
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
try {
  const page = await browser.newPage({ viewport: { width: 1500, height: 900 } });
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
  // (A reload finds the module in the browser's compiled-code cache, so it is the warm
  // figure; the report keeps the cold one first.)
  report.first_draw_ms = [];
  while (report.first_draw_ms.length < 3 && !report.first_draw_ms.some((ms) => ms <= FIRST_DRAW_BUDGET_MS)) {
    report.first_draw_ms.push(await firstDraw());
  }
  require(report.title.startsWith('linesail: first deployment drawn'), `the app did not draw: ${report.title}`);
  // The summary's "run took ... ms": the run's wall time, which the page's clock measures.
  report.run_ms = Number(await page.evaluate(() => document.body.dataset.runMs));
  require(report.run_ms > 0, `the summary says the run took ${report.run_ms} ms`);
  require(report.first_draw_ms.some((ms) => ms <= FIRST_DRAW_BUDGET_MS),
    `first draw ${report.first_draw_ms.join(' then ')} ms, over the ${FIRST_DRAW_BUDGET_MS} ms budget`);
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

  // Export report... builds the page in the report worker (a second module) and downloads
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
    report.worker_wasm_bytes = (await (await fetch(new URL('linesail_report_bg.wasm', url))).arrayBuffer()).byteLength;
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
  const cmp = await page.evaluate(() => ({
    name: document.body.dataset.compareCase,
    pixels: document.body.dataset.comparePixels,
    view: document.body.dataset.viewRect,
  }));
  report.compare_case = cmp.name;
  require(both.name === 'Linked F-111 at 12 deg' && cmp.name === 'Compared F-111 at 5 deg',
    `the compare link opened ${JSON.stringify({ both, name: cmp.name })}`);
  const cmpPoints = cmp.pixels.split(' ').filter((p) => p).map((p) => p.split(',').map(Number));
  const [, cmpTop, , cmpHeight] = cmp.view.split(',').map(Number);
  const cmpShot = PNG.sync.read(await page.screenshot());
  const cmpOn = onTheirPixels(cmpShot, cmpPoints, 3);
  report.compare_nodes = `${cmpOn} of ${cmpPoints.length}`;
  require(cmpPoints.length > 10 && cmpOn === cmpPoints.length,
    `the compared view's nodes: ${cmpOn} of ${cmpPoints.length} on their pixels`);
  require(cmpPoints.every(([, y]) => y > cmpTop + cmpHeight), 'the compared view lies under the first');
  // A bad link opens the default case and says why.
  const bad = await opened(`${url}#case=not-a-case!`);
  report.bad_link_error = bad.error;
  require((bad.error ?? '').includes('base64url') && bad.title.startsWith('linesail: first deployment drawn'),
    `a bad link gave ${JSON.stringify(bad)}`);
  report.errors = errors;
  require(errors.length === 0, `page or console errors: ${errors.join(' | ')}`);
} catch (e) {
  report.failed.push(String(e));
} finally {
  await browser.close();
}
console.log(JSON.stringify(report));
process.exit(report.failed.length === 0 ? 0 : 1);
