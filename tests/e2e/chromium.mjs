// Debian's headless Chromium as the browser tests and `npm run bench:page` launch it:
// the binary itself (the wrapper adds flags of its own, TOOLCHAIN.md P10), no network
// of its own, WebGL through SwiftShader.
import { existsSync } from 'node:fs';

import { chromium } from 'playwright-core';

export function launchChromium() {
  const executablePath = ['/usr/lib/chromium/chromium', '/usr/bin/chromium'].find((p) => existsSync(p));
  if (!executablePath) throw new Error('Chromium not found: run scripts/setup.sh (apt-get install chromium)');
  return chromium.launch({
    executablePath,
    headless: true,
    args: [
      '--no-sandbox',
      '--disable-gpu',
      '--disable-quic',
      '--no-first-run',
      '--disable-background-networking',
      '--disable-component-update',
      '--disable-sync',
      '--use-angle=swiftshader',
      '--enable-unsafe-swiftshader',
    ],
  });
}
