// What the browser tests share: a `bioaware serve` on a free port (its summary on exit), the
// chromium context (Debian's, through playwright-core from web/'s npm packages), check().
import { spawn } from 'node:child_process';
import { createRequire } from 'node:module';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const repo = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const require = createRequire(path.join(repo, 'web', 'package.json'));
const { chromium } = require('playwright-core');

export function check(cond, what) {
  if (!cond) throw new Error('check failed: ' + what);
  console.log('ok -', what);
}

/** `bioaware serve` with `args` on 127.0.0.1:0; resolves to { proc, port, output() }. */
export function startServer(bin, webRoot, args = []) {
  const record = fs.mkdtempSync(path.join(os.tmpdir(), 'bioaware-e2e-rec-'));
  const proc = spawn(bin, ['serve', '--bind', '127.0.0.1:0', '--web-root', webRoot, '--record', record, '--json', ...args],
    { stdio: ['ignore', 'pipe', 'pipe'] });
  let out = '';
  proc.stdout.on('data', (d) => { out += d; });
  return new Promise((resolve, reject) => {
    let err = '';
    const timer = setTimeout(() => reject(new Error('server did not start: ' + err)), 20000);
    proc.stderr.on('data', (d) => {
      err += d;
      const m = err.match(/127\.0\.0\.1:(\d+)\//);
      if (m) { clearTimeout(timer); resolve({ proc, port: Number(m[1]), output: () => out }); }
    });
    proc.on('exit', (code) => reject(new Error(`server exited ${code}: ${err}`)));
  });
}

/** A headless chromium context in a fresh profile directory; resolves to { context, close() }. */
export async function launchBrowser() {
  const userDataDir = fs.mkdtempSync(path.join(os.tmpdir(), 'bioaware-e2e-chromium-'));
  const context = await chromium.launchPersistentContext(userDataDir, {
    executablePath: '/usr/bin/chromium',
    headless: true,
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
      '--disable-background-networking', '--disable-component-update', '--disable-sync',
      '--enable-unsafe-swiftshader', '--use-angle=swiftshader'],
    viewport: { width: 1500, height: 1000 },
  });
  return { context, async close() { await context.close(); fs.rmSync(userDataDir, { recursive: true, force: true }); } };
}

/** SIGINT to the server; true when it exited 0 with a summary that recorded every tick. */
export async function finishServer(server) {
  server.proc.kill('SIGINT');
  const code = await new Promise((r) => server.proc.on('exit', r));
  try {
    const summary = JSON.parse(server.output());
    console.log(`server: ${summary.ticks} ticks, ${summary.recorded_samples} recorded, loop ${summary.loop_rate_Hz.toFixed(1)} Hz, worst period ${summary.worst_period_ms.toFixed(2)} ms`);
    return code === 0 && summary.recorded_samples === summary.ticks;
  } catch {
    console.error('FAIL: no server summary');
    return false;
  }
}
