// Headless Chromium that can reach 127.0.0.1 and nothing else, for the
// console checks. Three fences: the URL under test must be a loopback one;
// no host name but 127.0.0.1 resolves (--host-resolver-rules); and every
// request a page makes to any other host, a literal IP of a private range
// included, is aborted before it leaves the browser (context.route).
import { chromium } from 'playwright-core';

/// Exits 2 unless `url` is http://127.0.0.1[:PORT]/...
export function requireLoopbackUrl(url, usage) {
  let u;
  try { u = new URL(url); } catch { usage(`--url is not a URL: '${url}'`); }
  if (u.protocol !== 'http:' || u.hostname !== '127.0.0.1') usage(`--url must be http://127.0.0.1:PORT/, got '${url}'`);
}

/// The browser: no sandbox as root, no GPU, no background connections.
export function launchLoopbackBrowser(executablePath) {
  return chromium.launch({
    executablePath,
    headless: true,
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
      '--disable-background-networking', '--disable-component-update', '--disable-sync',
      '--host-resolver-rules=MAP * ~NOTFOUND, EXCLUDE 127.0.0.1', '--no-proxy-server'],
  });
}

/// A browser context whose requests go to 127.0.0.1 only (the others are aborted).
export async function loopbackContext(browser, options) {
  const context = await browser.newContext(options);
  await context.route('**/*', (route) => {
    const url = new URL(route.request().url());
    const local = url.hostname === '127.0.0.1' || url.protocol === 'data:' || url.protocol === 'blob:';
    return local ? route.continue() : route.abort('addressunreachable');
  });
  return context;
}
