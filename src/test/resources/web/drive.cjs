// Drives the installed Chromium through playwright-core for the web page tests (org.treps.web.Chromium):
// node drive.cjs PLAN.json prints one JSON line of results. The plan names the page, the viewport, extra browser
// flags and a list of steps; every wait is on the canvas's data-frames, never a sleep.
'use strict';
const fs = require('fs');
const plan = JSON.parse(fs.readFileSync(process.argv[2], 'utf8'));
const { chromium } = require(plan.playwright);

const FLAGS = ['--no-sandbox', '--disable-gpu', '--no-first-run', '--disable-background-networking', '--disable-component-update',
  '--disable-sync', '--use-gl=swiftshader', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'];

(async () => {
  const out = { console: [], pageErrors: [], results: [] };
  const browser = await chromium.launch({ executablePath: plan.chromium, headless: true, args: FLAGS.concat(plan.flags || []) });
  try {
    const page = await browser.newPage({ viewport: { width: plan.width, height: plan.height }, deviceScaleFactor: 1 });
    page.on('console', m => out.console.push({ type: m.type(), text: m.text() }));
    page.on('pageerror', e => out.pageErrors.push(String(e)));
    page.on('response', r => { if (r.status() >= 400) out.pageErrors.push('HTTP ' + r.status() + ' ' + r.url()); });
    page.on('requestfailed', r => out.pageErrors.push('request failed: ' + r.url()));
    const frames = () => page.$eval('#treps', c => Number(c.dataset.frames));
    // a frame after the n-th, with every map the view needs (a large canvas's tiles come some frames after a zoom)
    const waitFrames = async (after) => {
      await page.waitForFunction(n => { const c = document.getElementById('treps'); return Number(c.dataset.frames) > n && c.dataset.level === 'full'; },
        after, { timeout: plan.timeoutMs || 60000, polling: 'raf' });
    };
    const t0 = Date.now();
    await page.goto(plan.url);
    // a large canvas draws its overview first: the steps run on the maps its view needs
    await waitFrames(0);
    out.firstFrameMs = Date.now() - t0;
    out.timings = await page.$eval('#treps', c => ({ script: Number(c.dataset.scriptMs), maps: Number(c.dataset.loadMs),
      firstFrame: Number(c.dataset.firstFrameMs), firstLevel: c.dataset.firstLevel || '', fullFrame: Number(c.dataset.fullFrameMs),
      firstFrameTileScripts: Number(c.dataset.firstFrameTileScripts || 0) }));
    out.navigationToFrameMs = out.timings.firstFrame;
    for (const step of plan.steps || []) {
      const r = { step: step.do };
      if (step.do === 'pixels') {
        Object.assign(r, await page.evaluate(() => window.treps.pixels()));
      } else if (step.do === 'view') {
        r.view = await page.$eval('#treps', c => c.dataset.view);
        r.hash = await page.evaluate(() => location.hash);
      } else if (step.do === 'hash') {
        const n = await frames();
        await page.evaluate(h => { location.hash = h; }, step.hash);
        await waitFrames(n);
      } else if (step.do === 'mouse') {
        const n = await frames();
        await page.mouse.move(step.x, step.y);
        await waitFrames(n);
      } else if (step.do === 'drag') {
        const n = await frames();
        await page.mouse.move(step.from[0], step.from[1]);
        await page.mouse.down();
        const steps = step.steps || 8;
        for (let i = 1; i <= steps; i++)
          await page.mouse.move(step.from[0] + (step.to[0] - step.from[0]) * i / steps, step.from[1] + (step.to[1] - step.from[1]) * i / steps);
        await page.mouse.up();
        await waitFrames(n);
      } else if (step.do === 'touchDrag') {
        // a finger: pointer events of type touch through the DevTools protocol
        const client = await page.context().newCDPSession(page);
        const n = await frames();
        const at = (x, y) => [{ x, y, id: 1 }];
        await client.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: at(step.from[0], step.from[1]) });
        const steps = step.steps || 8;
        for (let i = 1; i <= steps; i++)
          await client.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints:
            at(step.from[0] + (step.to[0] - step.from[0]) * i / steps, step.from[1] + (step.to[1] - step.from[1]) * i / steps) });
        await client.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
        await waitFrames(n);
      } else if (step.do === 'wheel') {
        const n = await frames();
        await page.mouse.move(step.x, step.y);
        await page.mouse.wheel(0, step.dy);
        await waitFrames(n);
      } else if (step.do === 'key') {
        const n = await frames();
        await page.focus('#treps');
        await page.keyboard.press(step.key);
        await waitFrames(n);
      } else if (step.do === 'click') {
        // a real click on a control of the page's bar, as a visitor's mouse gives it
        const n = await frames();
        await page.click(step.selector);
        await waitFrames(n);
      } else if (step.do === 'screenshot') {
        // the whole page as a visitor sees it, bar and all (docs' figures: scripts/web-screenshot.sh)
        await page.screenshot({ path: step.path });
      } else if (step.do === 'evaluate') {
        r.value = await page.evaluate(step.expression);
      } else if (step.do === 'compileAll') {
        r.failures = await page.evaluate(() => window.treps.compileAll());
      } else if (step.do === 'fps') {
        // frames the page draws back to back for the given time, each one finished (gl.finish through readPixels of 1 px)
        r.fps = await page.evaluate(ms => new Promise(resolve => {
          const c = document.getElementById('treps');
          const start = performance.now(), first = Number(c.dataset.frames);
          let x = 0;
          function tick() {
            x = (x + 1) % 2;
            const e = new PointerEvent('pointermove', { clientX: 10 + x * 20, clientY: 10, pointerType: 'mouse', bubbles: true });
            c.dispatchEvent(e);
            if (performance.now() - start < ms) requestAnimationFrame(tick);
            else resolve((Number(c.dataset.frames) - first) * 1000 / (performance.now() - start));
          }
          requestAnimationFrame(tick);
        }), step.ms || 3000);
      }
      out.results.push(r);
    }
  } finally {
    await browser.close();
  }
  process.stdout.write(JSON.stringify(out) + '\n');
})().catch(e => { process.stdout.write(JSON.stringify({ fatal: String(e && e.stack || e) }) + '\n'); process.exit(1); });
