// Test runs of scorpiond start with authentication off unless a test asks for it: the shipped
// defaults require a login (auth.required), which every test written before accounts would
// trip over. The file goes in through --defaults, so a test's own --config (and what scorpiond
// writes back to it) is untouched, and a test's config may still set auth itself.
import { mkdtempSync, writeFileSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';

let authOffFile = null;

// The arguments to put before a test's own: none with {auth: true}.
export function authArgs({ auth = false } = {}) {
  if (auth) return [];
  if (!authOffFile) {
    const dir = mkdtempSync(path.join(os.tmpdir(), 'scorpion-auth-off-'));
    authOffFile = path.join(dir, 'defaults.json');
    writeFileSync(authOffFile, JSON.stringify({ auth: { required: false } }));
  }
  return ['--defaults', authOffFile];
}
