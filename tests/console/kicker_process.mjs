// Starts a kicker command with --console on a free port and waits for the
// address and token it prints; collects what it writes; stops it.
import { spawn } from 'node:child_process';
import path from 'node:path';

export const root = process.env.KICKER_ROOT || path.resolve(import.meta.dirname, '../..');
export const kicker = process.env.KICKER_BIN || path.join(root, 'build/agents/cli/kicker');

export function startKicker(args, { timeoutMs = 120000 } = {}) {
  const child = spawn(kicker, [...args, '--console', '127.0.0.1:0'], { cwd: root, stdio: ['ignore', 'pipe', 'pipe'] });
  const out = { stdout: '', stderr: '' };
  child.stdout.on('data', (d) => { out.stdout += d; });
  const exited = new Promise((resolve) => child.on('exit', (code, signal) => resolve({ code, signal })));
  const ready = new Promise((resolve, reject) => {
    const timer = setTimeout(() => reject(new Error(`no console address within ${timeoutMs} ms:\n${out.stderr}`)), timeoutMs);
    child.stderr.on('data', (d) => {
      out.stderr += d;
      const m = out.stderr.match(/console: (http:\/\/[^/\s]+)\/#token=([0-9a-f]+)/);
      if (m) {
        clearTimeout(timer);
        resolve({ base: m[1], token: m[2] });
      }
    });
    exited.then((e) => { clearTimeout(timer); reject(new Error(`kicker exited (${e.code}) before the console started:\n${out.stderr}`)); });
  });
  return { child, out, exited, ready };
}
