// A screenshot of a page of `unpile view`, from Debian's headless Chromium (docs/format.md, "view").
//   node web/screenshot.mjs PAGE.html OUT.png [WIDTH HEIGHT]
import { chromium } from 'playwright-core';
import { pathToFileURL } from 'node:url';
import { resolve } from 'node:path';

const [page, out, width = '640', height = '420'] = process.argv.slice(2);
const browser = await chromium.launch({
  executablePath: process.env.UNPILE_CHROMIUM || '/usr/bin/chromium',
  args: ['--headless', '--no-sandbox', '--disable-gpu', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
});
try {
  const tab = await browser.newPage({ viewport: { width: Number(width), height: Number(height) } });
  await tab.goto(pathToFileURL(resolve(page)).href);
  await tab.waitForFunction(() => window.unpileView && window.unpileView.ready, null, { timeout: 30000 });
  await tab.screenshot({ path: out });
} finally {
  await browser.close();
}
