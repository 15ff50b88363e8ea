// CPU time of this run's Chromium GPU process (Linux /proc). With SwiftShader the GPU is that
// process's threads, so its CPU time is the frame's GPU work, and unlike wall time it hardly moves
// when other programs load the machine (wall time under load favours passes that spread over
// more threads). Null where /proc or the process cannot be found.
import { execFileSync } from 'node:child_process';
import { readFileSync } from 'node:fs';

const TICK_MS = 10; // USER_HZ is 100 on Linux

function stat(pid: number): string[] | null {
  try {
    return readFileSync(`/proc/${pid}/stat`, 'utf8').split(') ')[1]!.split(' ');
  } catch {
    return null;
  }
}

/** The GPU process started by this Node process (a descendant of it), or null. */
export function findGpuProcess(): number | null {
  let lines: string[];
  try {
    lines = execFileSync('ps', ['-eo', 'pid,args'], { encoding: 'utf8' }).split('\n');
  } catch {
    return null;
  }
  for (const line of lines) {
    if (!line.includes('--type=gpu-process')) continue;
    const pid = Number(line.trim().split(/\s+/)[0]);
    let p = pid;
    for (let depth = 0; depth < 6 && p > 1; depth++) {
      const ppid = Number(stat(p)?.[1] ?? 0);
      if (ppid === process.pid) return pid;
      p = ppid;
    }
  }
  return null;
}

/** User + system CPU ms of `pid` so far, or null. */
export function cpuMs(pid: number | null): number | null {
  const f = pid === null ? null : stat(pid);
  return f ? (Number(f[11]) + Number(f[12])) * TICK_MS : null;
}
