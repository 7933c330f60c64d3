// Opens an HTML report in Debian's headless Chromium (through playwright-core) and checks what
// an animator relies on: the scene appears, nothing logs an error, playing advances the
// animation time, the scrubber moves the character; in a 1280x800 window the verdict shows
// without scrolling and nothing overflows sideways. Screenshots go to OUT_DIR.
//
//   node tools/report-viewer/browser_test.js REPORT.html OUT_DIR [--screenshot-only PNG]
//
// Exit codes: 0 passed, 1 failed, 77 skipped (no Chromium or no playwright-core: tools/setup.sh
// installs both).
'use strict';
const fs = require('fs');
const os = require('os');
const path = require('path');
const { pathToFileURL } = require('url');

const CHROMIUM = process.env.POISE_CHROMIUM || '/usr/bin/chromium';
const SKIP = 77;

function fail(message) {
  console.error('FAIL: ' + message);
  process.exitCode = 1;
}

// A copy of the page whose report has a `bullet` key in the layout docs/report.md names.
function withBulletKey(page, copy) {
  const html = fs.readFileSync(page, 'utf8');
  const open = '<script type="application/json" id="poise-data">';
  const start = html.indexOf(open) + open.length;
  const end = html.indexOf('</script>', start);
  const data = JSON.parse(html.slice(start, end));
  const frames = data.report.trajectory.frames.length;
  const run = (scale, fell) => ({
    tracking_rms_mm: 10 * scale, tracking_max_mm: 25 * scale, root_drift_m: 0.01 * scale, fell,
    fell_at_s: fell ? 0.5 : null, error_mm: Array.from({ length: frames }, (_, t) => scale * (5 + t)),
  });
  const had = Boolean(data.report.bullet);
  data.report.bullet = { cleaned_ff: run(1, false), cleaned_pd: run(0.5, false), input_pd: run(4, true),
    cleaned_tracking: run(0.3, false), input_tracking: run(3, true) };
  const json = JSON.stringify(data).replace(/<\//g, '<\\/');
  fs.writeFileSync(copy, html.slice(0, start) + json + html.slice(end));
  return { copy, had };
}

async function main() {
  const [report, outDir, flag, shotPath] = process.argv.slice(2);
  if (!report || !outDir) {
    console.error('usage: browser_test.js REPORT.html OUT_DIR [--screenshot-only PNG]');
    return 2;
  }
  let chromium;
  try {
    ({ chromium } = require('playwright-core'));
  } catch (e) {
    console.log('SKIP: playwright-core is not installed (tools/setup.sh installs it into tools/report-viewer)');
    return SKIP;
  }
  if (!fs.existsSync(CHROMIUM)) {
    console.log(`SKIP: no Chromium at ${CHROMIUM} (tools/setup.sh installs Debian's chromium)`);
    return SKIP;
  }
  fs.mkdirSync(outDir, { recursive: true });
  // As root, Chromium needs --no-sandbox; a fresh profile and no background traffic keep
  // the run independent of anything else on the machine.
  const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'poise-chromium-'));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: CHROMIUM,
    headless: true,
    viewport: { width: 1400, height: 1000 },
    args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--disable-background-networking',
      '--disable-component-update', '--disable-sync', '--no-first-run'],
  });
  try {
    const page = context.pages()[0] || (await context.newPage());
    const errors = [];
    const requests = [];
    page.on('console', (m) => { if (m.type() === 'error') errors.push('console: ' + m.text()); });
    page.on('pageerror', (e) => errors.push('page error: ' + e.message));
    page.on('request', (r) => { if (!/^(file|data|blob):/.test(r.url())) requests.push(r.url()); });
    await page.goto(pathToFileURL(path.resolve(report)).href);
    await page.waitForFunction(() => window.poiseViewer && window.poiseViewer.ready, null, { timeout: 60000 });
    const view = page.locator('#view canvas');

    if (flag === '--screenshot-only') {
      // The README's picture: a frame in the middle of the clip, the whole page's top.
      await page.evaluate(() => { window.poiseViewer.pause(); window.poiseViewer.setFrame(Math.floor(window.poiseViewer.frames * 0.55)); });
      await page.waitForTimeout(200);
      // What a 1280x800 window shows first: the verdict above the playback.
      await page.setViewportSize({ width: 1280, height: 800 });
      await page.evaluate(() => window.scrollTo(0, 0));
      await page.waitForTimeout(200);
      await page.screenshot({ path: shotPath, clip: { x: 0, y: 0, width: 1280, height: 800 } });
      console.log('wrote ' + shotPath);
      return errors.length ? (errors.forEach((e) => console.error(e)), 1) : 0;
    }

    // In a 1280x800 window (a laptop's browser): the verdict is in view before any scrolling,
    // states its thresholds and the hand of god before and after, and the page is no wider
    // than the window.
    await page.setViewportSize({ width: 1280, height: 800 });
    await page.evaluate(() => window.scrollTo(0, 0));
    await page.waitForTimeout(200);
    const fit = await page.evaluate(() => {
      const v = document.getElementById('verdict').getBoundingClientRect();
      return { top: v.top, bottom: v.bottom, height: v.height, text: document.getElementById('verdict').innerText,
        scrollWidth: document.documentElement.scrollWidth, clientWidth: document.documentElement.clientWidth,
        verdict: window.poiseViewer.verdict };
    });
    if (!(fit.height > 0 && fit.top >= 0 && fit.bottom <= 800))
      fail(`the verdict is not in view at 1280x800 without scrolling: top ${fit.top}, bottom ${fit.bottom}`);
    if (!/^(Physically valid|Not physically valid)/.test(fit.text)) fail(`the verdict reads: ${fit.text}`);
    if (!/hand of god/.test(fit.text) || !/Newton residual .* 0\.001 bw/.test(fit.text) || !/penetration/.test(fit.text)
        || !/complementarity/.test(fit.text) || !/foot sliding/.test(fit.text))
      fail(`the verdict does not state the hand of god and its thresholds: ${fit.text}`);
    if (!fit.verdict || fit.verdict.valid !== fit.verdict.checks.every((c) => c.pass)) fail('verdict and checks disagree');
    if (fit.scrollWidth > 1280) fail(`the page is ${fit.scrollWidth} px wide in a 1280-px window: it scrolls sideways`);
    await page.screenshot({ path: path.join(outDir, 'report-1280x800.png') });
    if (!process.exitCode)
      console.log(`1280x800: verdict "${fit.text.split('\n')[0]}" at ${Math.round(fit.top)}..${Math.round(fit.bottom)} px, `
        + `page ${fit.scrollWidth} px wide`);

    // Playing advances the animation time.
    await page.evaluate(() => { window.poiseViewer.setFrame(0); window.poiseViewer.play(); });
    const t0 = await page.evaluate(() => window.poiseViewer.time());
    await page.waitForTimeout(400);
    const t1 = await page.evaluate(() => window.poiseViewer.time());
    if (!(t1 !== t0)) fail(`the animation time did not advance while playing (${t0} -> ${t1})`);
    else console.log(`playing: time ${t0.toFixed(3)} s -> ${t1.toFixed(3)} s`);

    // The scrubber moves the character: first and last frame, through the page's own control.
    const frames = await page.evaluate(() => window.poiseViewer.frames);
    const scrub = async (frame) => {
      await page.locator('#scrubber').evaluate((el, f) => {
        el.value = String(f);
        el.dispatchEvent(new Event('input', { bubbles: true }));
      }, frame);
      await page.waitForTimeout(150);
      return page.evaluate(() => ({ frame: window.poiseViewer.frame, playing: window.poiseViewer.playing,
        pelvis: window.poiseViewer.outputPelvis() }));
    };
    const first = await scrub(0);
    const shotFirst = await view.screenshot({ path: path.join(outDir, 'report-first-frame.png') });
    const last = await scrub(frames - 1);
    const shotLast = await view.screenshot({ path: path.join(outDir, 'report-last-frame.png') });
    await page.screenshot({ path: path.join(outDir, 'report-page.png'), fullPage: true });
    if (first.frame !== 0 || last.frame !== frames - 1) fail(`scrubber frames ${first.frame}, ${last.frame}`);
    if (first.playing || last.playing) fail('scrubbing must pause the playback');
    const moved = Math.hypot(...first.pelvis.map((v, i) => v - last.pelvis[i]));
    if (!(moved > 0.01)) fail(`the pelvis moved ${moved} m between the first and last frame`);
    if (shotFirst.equals(shotLast)) fail('the screenshots of the first and last frame are identical');
    else console.log(`scrubber: pelvis moved ${moved.toFixed(3)} m, screenshots differ`);

    const plots = await page.locator('#plots svg').count();
    const rows = await page.locator('#tables tr').count();
    if (plots < 19) fail(`expected the 16 corner plots and 3 more, found ${plots} plots`);
    if (rows < 20) fail(`expected the report's tables, found ${rows} rows`);
    if (requests.length) fail('the report fetched from the network: ' + requests.join(', '));
    for (const e of errors) fail(e);

    // The Bullet playback's key (issue 5), when a report carries it: a plot and a table more,
    // still no error. Checked on a copy of the page with the key added to its data.
    // A page validated already (`--validate`) has the plot: the copy then replaces its data.
    const { copy: bulletPage, had: hadBullet } = withBulletKey(report, path.join(outDir, 'report-with-bullet.html'));
    errors.length = 0;
    await page.goto(pathToFileURL(bulletPage).href);
    await page.waitForFunction(() => window.poiseViewer && window.poiseViewer.ready, null, { timeout: 60000 });
    const bulletPlots = await page.locator('#plots svg').count();
    const bulletRuns = await page.evaluate(() => {
      const h = [...document.querySelectorAll('#tables h2')].find((e) => e.textContent === 'Bullet ragdoll playback');
      return h ? [...h.nextElementSibling.querySelectorAll('td:first-child')].map((td) => td.textContent) : [];
    });
    const wantPlots = hadBullet ? plots : plots + 1;
    if (bulletPlots !== wantPlots) fail(`bullet: ${bulletPlots} plots, want ${wantPlots}`);
    if (bulletRuns.join() !== 'cleaned_ff,cleaned_pd,input_pd,cleaned_tracking,input_tracking') fail(`bullet table rows: ${bulletRuns.join()}`);
    const ragdollLine = await page.evaluate(() => document.getElementById('verdict').innerText);
    if (!/ragdoll with feedforward: stayed up/.test(ragdollLine)) fail(`the verdict lacks the ragdoll: ${ragdollLine}`);
    if (!/tracking controller: stayed up/.test(ragdollLine)) fail(`the verdict lacks the tracking run: ${ragdollLine}`);
    for (const e of errors) fail('with bullet: ' + e);
    if (!process.exitCode) console.log(`bullet key: a tracking plot and a table of ${bulletRuns.join(', ')}`);
    if (!process.exitCode) console.log(`passed: ${plots} plots, ${rows} table rows, screenshots in ${outDir}`);
    return process.exitCode || 0;
  } finally {
    await context.close();
    fs.rmSync(profile, { recursive: true, force: true });
  }
}

main().then((code) => { process.exitCode = code; }, (e) => { console.error('FAIL: ' + (e.stack || e)); process.exitCode = 1; });
