// Measures a large canvas's page in headless Chromium (scripts/web-large.sh): the first frame after navigation (the
// overview), the first frame with every map the whole-canvas view needs, then one pixel a texel over the corner of
// four full-resolution tiles (the tile scripts fetched, the time until they are drawn), then a walk across the
// canvas at that zoom (the tiles resident stay within the page's budget).
// node web-large.cjs PLAYWRIGHT CHROMIUM URL SIDE CORNER
'use strict';
const [playwright, executablePath, url, sideText, cornerText] = process.argv.slice(2);
const { chromium } = require(playwright);
const FLAGS = ['--no-sandbox', '--disable-gpu', '--no-first-run', '--disable-background-networking', '--disable-component-update',
  '--disable-sync', '--use-gl=swiftshader', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'];
const side = Number(sideText), corner = Number(cornerText), W = 1280, H = 720;

(async () => {
  const browser = await chromium.launch({ executablePath, headless: true, args: FLAGS });
  const page = await browser.newPage({ viewport: { width: W, height: H }, deviceScaleFactor: 1 });
  const errors = [];
  page.on('console', m => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', e => errors.push(String(e)));
  const full = () => page.waitForFunction(() => { const c = document.getElementById('treps'); return c.dataset.level === 'full'; },
    null, { polling: 'raf', timeout: 170000 });
  const tiles = () => page.evaluate(() => window.treps.tiles());
  await page.goto(url);
  await page.waitForFunction(() => Number(document.getElementById('treps').dataset.frames) > 0, null, { polling: 'raf', timeout: 60000 });
  await full();
  const t = await page.$eval('#treps', c => ({ first: Number(c.dataset.firstFrameMs), level: c.dataset.firstLevel,
    scripts: Number(c.dataset.firstFrameTileScripts), full: Number(c.dataset.fullFrameMs) }));
  console.log(`first frame ${t.first} ms after navigation (${t.level} maps, ${t.scripts} tile scripts loaded); the whole canvas at 1280x720 `
    + `complete at ${t.full} ms with tiles ${JSON.stringify((await tiles()).loaded)}`);
  // one pixel a texel: the canvas's fit is 720 px for the side
  const zoom = side / H, pan = corner / side - 0.5;
  const go = async (px, py) => {
    const before = (await tiles()).loaded.length, n = await page.$eval('#treps', c => Number(c.dataset.frames));
    const t0 = await page.evaluate(() => performance.now());
    await page.evaluate(h => { location.hash = h; }, `light=0.6,0.55,0.2&zoom=${zoom}&pan=${px},${py}`);
    await page.waitForFunction(n => Number(document.getElementById('treps').dataset.frames) > n && document.getElementById('treps').dataset.level === 'full',
      n, { polling: 'raf', timeout: 170000 });
    const after = await tiles(), t1 = await page.evaluate(() => performance.now());
    return { ms: Math.round(t1 - t0), fetched: after.loaded.slice(before), resident: after.resident.length, budget: after.budget };
  };
  const c = await go(pan, pan);
  console.log(`one pixel a texel at the corner (${corner}, ${corner}): ${c.fetched.length} tile scripts fetched ${JSON.stringify(c.fetched)}, `
    + `drawn ${c.ms} ms after the link changed; ${c.resident} tiles resident`);
  let most = 0, fetched = 0, slowest = 0;
  for (let i = 0; i <= 10; i++) {
    const r = await go(-0.45 + 0.09 * i, -0.45 + 0.09 * i);
    most = Math.max(most, r.resident); fetched += r.fetched.length; slowest = Math.max(slowest, r.ms);
  }
  console.log(`a walk along the diagonal in 11 views: ${fetched} tile scripts fetched, at most ${most} tiles resident (budget ${c.budget}), `
    + `slowest view complete in ${slowest} ms`);
  console.log(errors.length ? 'errors: ' + errors.join(' | ') : 'no console errors');
  await browser.close();
})().catch(e => { console.error(e); process.exit(1); });
