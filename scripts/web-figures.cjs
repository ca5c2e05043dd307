// Measures the sample's page in headless Chromium (scripts/web-figures.sh): the first lit frame after navigation
// (performance.now() at the first draw, which counts from the navigation's start), and the frames drawn per second
// while the pointer moves the light on every animation frame, at 1280x720 with shadows on and off.
'use strict';
const [playwright, executablePath, fileUrl, httpUrl, runsText] = process.argv.slice(2);
const { chromium } = require(playwright);
const FLAGS = ['--no-sandbox', '--disable-gpu', '--no-first-run', '--disable-background-networking', '--disable-component-update',
  '--disable-sync', '--use-gl=swiftshader', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'];
const median = a => a.slice().sort((x, y) => x - y)[Math.floor(a.length / 2)];

async function firstFrame(browser, url) {
  const page = await browser.newPage({ viewport: { width: 1280, height: 720 } });
  await page.goto(url);
  await page.waitForFunction(() => document.getElementById('treps').dataset.fullFrameMs, null, { polling: 'raf', timeout: 60000 });
  const t = await page.$eval('#treps', c => ({ firstFrame: Number(c.dataset.firstFrameMs), level: c.dataset.firstLevel, full: Number(c.dataset.fullFrameMs),
    script: Number(c.dataset.scriptMs), maps: Number(c.dataset.loadMs) }));
  await page.close();
  return t;
}

async function fps(browser, url, ms) {
  const page = await browser.newPage({ viewport: { width: 1280, height: 720 } });
  await page.goto(url);
  await page.waitForFunction(() => document.getElementById('treps').dataset.fullFrameMs, null, { polling: 'raf', timeout: 60000 });
  const rate = await page.evaluate(ms => new Promise(resolve => {
    const c = document.getElementById('treps'), r = c.getBoundingClientRect();
    let start = 0, first = 0, i = 0;
    function tick(now) {
      if (!start) { start = now; first = Number(c.dataset.frames); }
      i++;
      // the pointer sweeps across the canvas: every animation frame a new light position, so a new frame to draw
      c.dispatchEvent(new PointerEvent('pointermove', { clientX: r.left + (i * 37) % r.width, clientY: r.top + r.height / 2, pointerType: 'mouse', bubbles: true }));
      if (now - start < ms) requestAnimationFrame(tick);
      else resolve((Number(c.dataset.frames) - first) * 1000 / (now - start));
    }
    requestAnimationFrame(tick);
  }), ms);
  await page.close();
  return rate;
}

(async () => {
  const runs = Number(runsText);
  for (const [name, url] of [['file://', fileUrl], ['static server', httpUrl]]) {
    const times = [];
    for (let i = 0; i < runs; i++) {
      // a fresh browser each run: nothing cached from the run before
      const browser = await chromium.launch({ executablePath, headless: true, args: FLAGS });
      times.push(await firstFrame(browser, url));
      await browser.close();
    }
    const ff = times.map(t => t.firstFrame), full = times.map(t => t.full);
    console.log(`first lit frame from ${name}, 1280x720 (${times[0].level} maps): median ${median(ff)} ms (runs: ${ff.join(', ')} ms; `
      + `the script starts at median ${median(times.map(t => t.script))} ms); first frame of the full maps: median ${median(full)} ms (runs: ${full.join(', ')} ms)`);
  }
  const browser = await chromium.launch({ executablePath, headless: true, args: FLAGS });
  for (const view of ['shadows=on', 'shadows=off&occlusion=off']) {
    const r = await fps(browser, fileUrl + '#light=0.3,0.3,0.6&' + view, 5000);
    console.log(`frames per second at 1280x720 (software WebGL, SwiftShader), ${view}: ${r.toFixed(1)}`);
  }
  await browser.close();
})().catch(e => { console.error(e); process.exit(1); });
