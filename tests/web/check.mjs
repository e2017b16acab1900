// Opens the linesail web build in headless Chromium (software WebGL2: no GPU, no WebGPU),
// waits until the app reports its first drawn deployment, takes a screenshot and checks
// that the deployment view is drawn: a white page with the chain's dark markers on it; then
// that saving the case and exporting the CSV and PNG download their files, and that Open...
// takes a case through the browser's file picker.
//
//   node tests/web/check.mjs URL SCREENSHOT.png
//
// Prints one JSON line with the figures; exits 1 when the check fails.
import { chromium } from 'playwright-core';
import { PNG } from 'pngjs';
import fs from 'node:fs';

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
let ok = false;
const report = { url };
try {
  const page = await browser.newPage({ viewport: { width: 1500, height: 900 } });
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  await page.goto(url);
  await page.waitForFunction(
    () => document.title.startsWith('linesail: first deployment drawn') || document.title.startsWith('linesail: failed'),
    null,
    { timeout: 120000 },
  );
  report.title = await page.title();
  report.first_draw_ms = Number((report.title.match(/drawn (\d+) ms/) ?? [])[1]);
  report.wasm_bytes = await page.evaluate(() =>
    performance.getEntriesByType('resource').filter((e) => e.name.endsWith('.wasm')).map((e) => e.encodedBodySize || e.decodedBodySize)[0]);
  await page.waitForTimeout(300);
  await page.screenshot({ path: out });
  const png = PNG.sync.read(fs.readFileSync(out));
  let white = 0;
  let ink = 0;
  for (let i = 0; i < png.data.length; i += 4) {
    const [r, g, b] = [png.data[i], png.data[i + 1], png.data[i + 2]];
    if (r > 250 && g > 250 && b > 250) white += 1;
    // The markers and chain of a single instant: dark navy (13, 26, 102).
    if (Math.abs(r - 13) < 30 && Math.abs(g - 26) < 30 && Math.abs(b - 102) < 40) ink += 1;
  }
  const pixels = png.width * png.height;
  report.white_fraction = white / pixels;
  report.marker_pixels = ink;
  report.errors = errors;
  // The toolbar's Save case as... and Export CSV... download their files. (egui draws on a
  // canvas: the buttons are found by where the 1500-wide toolbar lays them out. Each click
  // holds the button for 120 ms: egui counts a click only when press and release land in
  // different frames.)
  const downloaded = async (x, y) => {
    const [d] = await Promise.all([page.waitForEvent('download', { timeout: 20000 }), page.mouse.click(x, y, { delay: 120 })]);
    return { name: d.suggestedFilename(), text: fs.readFileSync(await d.path(), 'utf8') };
  };
  const ron = await downloaded(341, 12);
  report.case_download = ron.name;
  const csv = await downloaded(540, 12);
  report.csv_download = csv.name;
  const [pngDownload] = await Promise.all([page.waitForEvent('download', { timeout: 20000 }), page.mouse.click(442, 12, { delay: 120 })]);
  const picture = PNG.sync.read(fs.readFileSync(await pngDownload.path()));
  report.png_download = `${pngDownload.suggestedFilename()} ${picture.width}x${picture.height}`;
  const downloads_ok = ron.name === 'linesail_case.ron' && ron.text.startsWith('Case(') && ron.text.includes('F-111')
    && csv.name === 'linesail_history.csv' && csv.text.startsWith('t_s,')
    && pngDownload.suggestedFilename() === 'linesail_view.png' && picture.width > 400 && picture.height > 300;
  report.downloads_ok = downloads_ok;

  // Open... takes a case through the browser's file picker: the saved case, renamed.
  const renamed = ron.text.replace(/name: "[^"]*"/, 'name: "opened through the picker"');
  const picked = `${out}.case.ron`;
  fs.writeFileSync(picked, renamed);
  const [chooser] = await Promise.all([page.waitForEvent('filechooser', { timeout: 20000 }), page.mouse.click(240, 12, { delay: 120 })]);
  await chooser.setFiles(picked);
  await page.waitForFunction(() => document.title === 'linesail: opened through the picker', null, { timeout: 20000 });
  report.opened = await page.title();
  ok = report.title.startsWith('linesail: first deployment drawn') && report.white_fraction > 0.15 && ink > 300 && downloads_ok
    && report.opened === 'linesail: opened through the picker';
} catch (e) {
  report.error = String(e);
} finally {
  await browser.close();
}
console.log(JSON.stringify(report));
process.exit(ok ? 0 : 1);
