// Opens a linesail report (`linesail report ... --out FILE.html`) in headless Chromium with
// every request outside the file refused, prints it to PDF on A4 and on Letter, and checks:
// nothing was fetched, nothing logged an error, the figure cells are there, the page count,
// and that no chart can be cut at a page edge: every figure and every table kept whole
// (`break-inside: avoid`) is shorter than the printable page at that paper's width, so the
// printer moves it whole to the next page rather than cutting it.
//
//   node tests/web/report_print.mjs REPORT.html [FIRST_PAGE.png]
//
// Prints one JSON line with the figures and every failed requirement; exits 1 when any
// requirement fails. With FIRST_PAGE.png, also writes the first A4 page as the browser lays
// it out for print (the guide's picture).
import { chromium } from 'playwright-core';
import fs from 'node:fs';
import path from 'node:path';

const [report, firstPage] = process.argv.slice(2);
const MM = 96 / 25.4; // CSS px per mm
// The page's own @page margins (document/html.rs, STYLE): 14 mm at the sides, 14 mm at
// the top and 16 mm at the bottom.
const MARGIN = { side: 14, top: 14, bottom: 16 };
const PAPERS = { A4: [210, 297], Letter: [215.9, 279.4] };

const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium',
  headless: true,
  args: ['--no-sandbox', '--disable-background-networking', '--disable-component-update', '--no-first-run'],
});
const failures = [];
const fetched = [];
const errors = [];
const result = { report: path.basename(report), papers: {} };
const page = await browser.newPage();
await page.route('**/*', (route) => {
  const url = route.request().url();
  if (url.startsWith('file:') || url.startsWith('data:')) return route.continue();
  fetched.push(url);
  return route.abort();
});
page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
page.on('pageerror', (e) => errors.push(String(e)));
await page.goto('file://' + path.resolve(report));
result.cells = await page.evaluate(() => document.querySelectorAll('[data-json]').length);
if (result.cells === 0) failures.push('no figure cells');
const data = await page.evaluate(() => JSON.parse(document.getElementById('linesail-data').textContent));
if (!data || typeof data !== 'object') failures.push('no embedded JSON');
await page.emulateMedia({ media: 'print' });
for (const [name, [w, h]] of Object.entries(PAPERS)) {
  const width = Math.floor((w - 2 * MARGIN.side) * MM);
  const height = (h - MARGIN.top - MARGIN.bottom) * MM;
  await page.setViewportSize({ width, height: Math.floor(height) });
  const blocks = await page.evaluate(() =>
    [...document.querySelectorAll('figure, table, div.warning, div.ok')].map((e) => ({
      tag: e.tagName.toLowerCase() + (e.className ? '.' + e.className.split(' ')[0] : ''),
      height: e.getBoundingClientRect().height,
      width: e.getBoundingClientRect().width,
      keep: getComputedStyle(e).breakInside,
      long: e.classList.contains('long'),
    })));
  let tallest = 0;
  let widest = 0;
  for (const b of blocks) {
    widest = Math.max(widest, b.width);
    if (b.long) continue; // long tables (events, case fields) break between rows
    tallest = Math.max(tallest, b.height);
    if (b.keep !== 'avoid') failures.push(`${name}: a ${b.tag} may be cut (break-inside: ${b.keep})`);
    if (b.height >= height) failures.push(`${name}: a ${b.tag} is ${b.height.toFixed(0)} px, taller than the page's ${height.toFixed(0)} px`);
  }
  if (widest > width + 1) failures.push(`${name}: something is ${widest.toFixed(0)} px wide, wider than the page's ${width} px`);
  const pdf = await page.pdf({ format: name, printBackground: true, preferCSSPageSize: false });
  const pages = (pdf.toString('latin1').match(/\/Type\s*\/Page[^s]/g) || []).length;
  if (pages < 2) failures.push(`${name}: ${pages} pages`);
  result.papers[name] = { pages, pdf_bytes: pdf.length, tallest_px: Math.round(tallest), page_px: Math.round(height), blocks: blocks.length };
}
if (firstPage) {
  const [w, h] = PAPERS.A4;
  await page.setViewportSize({ width: Math.round(w * MM), height: Math.round(h * MM) });
  await page.addStyleTag({ content: `body { padding: ${MARGIN.top}mm ${MARGIN.side}mm; max-width: none; }` });
  await page.screenshot({ path: firstPage });
}
if (fetched.length) failures.push(`fetched ${fetched.join(', ')}`);
if (errors.length) failures.push(`errors: ${errors.join('; ')}`);
result.failures = failures;
console.log(JSON.stringify(result));
await browser.close();
process.exit(failures.length ? 1 : 0);
