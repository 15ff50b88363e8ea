// Command-line flags of the render benchmark (render.ts), parsed once and shared by its modules.
import { parseArgs } from 'node:util';

export const { values: flags } = parseArgs({
  options: {
    width: { type: 'string', default: '2560' },
    height: { type: 'string', default: '1080' },
    objects: { type: 'string', default: '200' },
    lights: { type: 'string', default: '2' },
    steps: { type: 'string', default: '16' },
    'distance-scale': { type: 'string', default: '1' },
    frames: { type: 'string', default: '10' },
    warmup: { type: 'string', default: '2' },
    'naive-frames': { type: 'string', default: '3' },
    'sweep-objects': { type: 'string', default: '50,200,500,1000,2000' },
    'sweep-lights': { type: 'string', default: '1,2,4,8,16,32' },
    'sweep-frames': { type: 'string', default: '5' },
    // sdf-2d's configurations tried (tiles per side × largest step); the fastest complete one races.
    'sdf2d-tiles': { type: 'string', default: '8,12,16,24' },
    'sdf2d-caps': { type: 'string', default: '16,32,64' },
    'sdf2d-grid-frames': { type: 'string', default: '3' },
    'sweep-variants': { type: 'string', default: 'tiled,sdf2d' },
    'no-sweep': { type: 'boolean', default: false },
    'no-naive': { type: 'boolean', default: false },
    // Skip (b), the memoised field as one tile: the slowest variant after naive (loaded machines).
    'no-memoised': { type: 'boolean', default: false },
    seed: { type: 'string', default: '1' },
    // JSON merged into the tiled variant's settings, e.g. '{"shadowScale":0.35}' (experiments).
    'tiled-settings': { type: 'string', default: '{}' },
    // JSON on top of those for a second tiled variant timed in the same rounds ("before/after").
    'tiled-alt': { type: 'string', default: '' },
    // Many-lights benchmarks (bench/lights.ts): their own page size, frames and sweep.
    'lights-width': { type: 'string', default: '1920' },
    'lights-height': { type: 'string', default: '1080' },
    'lights-frames': { type: 'string', default: '5' },
    'lights-sweep': { type: 'string', default: '1,4,16,64,256,1024,4096' },
    'lights-sweep-frames': { type: 'string', default: '3' },
    // Parts of the many-lights run: a, b, sweep (experiments time one alone).
    'lights-parts': { type: 'string', default: 'a,b,sweep' },
    'no-lights': { type: 'boolean', default: false },
    'only-lights': { type: 'boolean', default: false },
    // GI benchmarks (bench/gi.ts): 1920×1080 by default, their own frame count.
    'gi-width': { type: 'string', default: '1920' },
    'gi-height': { type: 'string', default: '1080' },
    'gi-frames': { type: 'string', default: '5' },
    // JSON merged into the GI case's settings for a second GI case timed in the same rounds
    // (before/after experiments), e.g. '{"giSteps":12}'.
    'gi-alt': { type: 'string', default: '' },
    // Parts of the GI run: a (GI against direct), b (1000 emitters against 10).
    'gi-parts': { type: 'string', default: 'a,b' },
    'no-gi': { type: 'boolean', default: false },
    'only-gi': { type: 'boolean', default: false },
  },
});
export const num = (k: keyof typeof flags) => Number(flags[k]);
export const list = (k: keyof typeof flags) => String(flags[k]).split(',').map(Number);
export const width = num('width');
export const height = num('height');
