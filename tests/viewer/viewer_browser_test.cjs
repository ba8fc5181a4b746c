// The replay viewer in headless Chromium, as a person would use it (docs/viewer.md): it opens
// DIR/viewer/index.html from the file system, checks the step counter, the mode and the header,
// that both canvases show something that changes between steps, steps to the end with the
// controls, and that the console stays free of errors. Screenshots go to OUT.
//   node viewer_browser_test.cjs VIEWER_DIR OUT [--chromium PATH] [--load-only]
// Exit 0: passed; 1: a check failed (each failure on its own line); 2: bad arguments.
'use strict';
const fs = require('fs');
const path = require('path');
const puppeteer = require('puppeteer-core');

function parseArgs(argv) {
  const a = { chromium: '/usr/bin/chromium', loadOnly: false, files: [] };
  for (let i = 0; i < argv.length; ++i) {
    if (argv[i] === '--chromium') a.chromium = argv[++i];
    else if (argv[i] === '--load-only') a.loadOnly = true;
    else a.files.push(argv[i]);
  }
  if (a.files.length !== 2) {
    console.error('usage: viewer_browser_test.cjs VIEWER_DIR OUT [--chromium PATH] [--load-only]');
    process.exit(2);
  }
  return a;
}

const failures = [];
function check(ok, what) {
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}`);
  if (!ok) failures.push(what);
}

// A canvas's pixels as the page shows them (a screenshot of the element), and how many differ.
async function shot(page, selector, file) {
  const el = await page.$(selector);
  return el.screenshot({ path: file, type: 'png' });
}
function differs(a, b) {
  if (a.length !== b.length) return true;
  let n = 0;
  for (let i = 0; i < a.length; ++i) n += a[i] !== b[i];
  return n > 0;
}
async function canvasStats(page, id) {  // the 2D canvas: distinct colours in a sample
  return page.evaluate((id) => {
    const c = document.getElementById(id);
    const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    const seen = new Set();
    for (let i = 0; i < d.length; i += 4 * 97) seen.add((d[i] << 16) | (d[i + 1] << 8) | d[i + 2]);
    return { colours: seen.size, width: c.width, height: c.height };
  }, id);
}
async function waitStep(page, i) {
  await page.waitForFunction((i) => window.gridnbvViewer && window.gridnbvViewer.drawn2d === i,
    { timeout: 20000 }, i);
}

async function main() {
  const a = parseArgs(process.argv.slice(2));
  const [dir, out] = a.files;
  const index = path.resolve(dir, 'index.html');
  if (!fs.existsSync(index)) {
    console.error(`${index}: no such file (run gridnbv explore --out DIR first)`);
    process.exit(2);
  }
  fs.mkdirSync(out, { recursive: true });
  const browser = await puppeteer.launch({
    executablePath: a.chromium,
    headless: true,
    args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
      '--window-size=1600,900'],
    defaultViewport: { width: 1600, height: 900 },
  });
  try {
    const page = await browser.newPage();
    const errors = [];
    page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
    page.on('pageerror', (e) => errors.push(String(e)));
    page.on('requestfailed', (r) => errors.push(`request failed: ${r.url()}`));
    const t0 = Date.now();
    await page.goto('file://' + index, { waitUntil: 'load', timeout: 60000 });
    await page.waitForFunction(() => window.gridnbvViewer && window.gridnbvViewer.ready,
      { timeout: 60000 });
    const loadS = (Date.now() - t0) / 1000;
    console.log(`loaded in ${loadS.toFixed(2)} s`);
    const steps = await page.evaluate(() => window.gridnbvViewer.steps);
    check(steps > 1, `the mission has ${steps} steps`);
    if (a.loadOnly) return;

    const text = async (id) => page.$eval('#' + id, (e) => e.textContent.trim());
    check(/^image 1 \/ \d+$/.test(await text('step')), `step counter at the start: "${await text('step')}"`);
    check((await text('mode')).length > 0, `mode at the start: "${await text('mode')}"`);
    const g0 = await canvasStats(page, 'grid');
    check(g0.colours >= 3, `the 2D canvas shows ${g0.colours} colours at the first step`);

    // To image 10 with the "next" button, as a person would click.
    const target = Math.min(9, steps - 1);
    for (let i = 0; i < target; ++i) await page.click('#next');
    await waitStep(page, target);
    const at10 = await text('step');
    check(at10.startsWith(`image ${target + 1} `), `step counter after ${target} clicks: "${at10}"`);
    const grid10 = await shot(page, '#grid', path.join(out, 'grid_step10.png'));
    const model10 = await shot(page, '#model', path.join(out, 'model_step10.png'));
    await page.screenshot({ path: path.join(out, 'viewer_step10.png') });
    const header10 = await text('header');
    check(/floor|explored/.test(header10), `header at image ${target + 1}: "${header10}"`);

    // To the end with the "end" button.
    await page.click('#last');
    await waitStep(page, steps - 1);
    const atEnd = await text('step');
    check(new RegExp(`^image \\d+ / \\d+$`).test(atEnd) &&
      (await page.evaluate(() => window.gridnbvViewer.step)) === steps - 1,
    `step counter at the end: "${atEnd}"`);
    check((await text('mode')).length > 0, `mode at the end: "${await text('mode')}"`);
    const gridEnd = await shot(page, '#grid', path.join(out, 'grid_end.png'));
    const modelEnd = await shot(page, '#model', path.join(out, 'model_end.png'));
    await page.screenshot({ path: path.join(out, 'viewer_end.png') });
    check(differs(grid10, gridEnd), 'the 2D view changed between image 10 and the end');
    check(differs(model10, modelEnd), 'the 3D view changed between image 10 and the end');
    const gEnd = await canvasStats(page, 'grid');
    check(gEnd.colours >= 4, `the 2D canvas shows ${gEnd.colours} colours at the end`);

    // The slider and the colour modes.
    await page.$eval('#slider', (s) => { s.value = '0'; s.dispatchEvent(new Event('input')); });
    await waitStep(page, 0);
    check((await text('step')).startsWith('image 1 '), 'the slider goes back to the first image');
    const hasError = await page.$eval('#colour-error', (e) => !e.disabled);
    if (hasError) {
      await page.click('#last');
      await waitStep(page, steps - 1);
      await page.click('#colour-error');
      const byError = await shot(page, '#model', path.join(out, 'model_end_error.png'));
      check(differs(byError, modelEnd), 'colouring by signed error changes the 3D view');
    }
    // Play a few frames.
    await page.$eval('#slider', (s) => { s.value = '0'; s.dispatchEvent(new Event('input')); });
    await page.click('#play');
    const played = await page.waitForFunction(() => window.gridnbvViewer.step >= 2,
      { timeout: 20000 }).then(() => true, () => false);
    await page.click('#play');
    check(played, 'play advances the steps');
    check(errors.length === 0, `no console errors${errors.length ? ': ' + errors.join(' | ') : ''}`);
  } finally {
    await browser.close();
  }
}

main().then(() => {
  if (failures.length) {
    console.error(`${failures.length} check(s) failed`);
    process.exit(1);
  }
  console.log('viewer browser test passed');
}, (e) => {
  console.error(`viewer browser test: ${e.message}`);
  process.exit(1);
});
