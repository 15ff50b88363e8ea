import type { StartDemo } from './types.js';

/** One live demo: its page text and lazy loaders for the code that runs and the same code as text. */
export interface DemoEntry {
  readonly id: string;
  readonly title: string;
  /** One or two sentences shown above the canvas. */
  readonly summary: string;
  /** File name under src/demos, shown above the source. */
  readonly file: string;
  /** True for demos of what sdf-2d could not do. */
  readonly beyond: boolean;
  readonly load: () => Promise<{ default: StartDemo }>;
  /** The demo file itself (`?raw`), so the source shown is exactly the source that runs. */
  readonly source: () => Promise<{ default: string }>;
}

export const demos: readonly DemoEntry[] = [
  {
    id: 'tunnel',
    title: 'Tunnel',
    file: 'tunnel.ts',
    summary: 'A winding cave carved out of rock with InvertedTunnel; three lights travel through it.',
    beyond: false,
    load: () => import('./tunnel.js'),
    source: () => import('./tunnel.ts?raw'),
  },
  {
    id: 'metaballs',
    title: 'Metaballs',
    file: 'metaballs.ts',
    summary: 'MetaCircles melt into each other with a smooth union as they drift past two lights.',
    beyond: false,
    load: () => import('./metaballs.js'),
    source: () => import('./metaballs.ts?raw'),
  },
  {
    id: 'rain',
    title: 'Rain',
    file: 'rain.ts',
    summary: 'A hundred and sixty Droplets fall in the wind past a flickering lamp.',
    beyond: false,
    load: () => import('./rain.js'),
    source: () => import('./rain.ts?raw'),
  },
  {
    id: 'blob',
    title: 'Blob',
    file: 'blob.ts',
    summary:
      'A soft character made of MetaCircles walks through the night, sweeping a Flashlight over the rocks.',
    beyond: false,
    load: () => import('./blob.js'),
    source: () => import('./blob.ts?raw'),
  },
  {
    id: 'thousands',
    title: 'Thousands of objects',
    file: 'thousands.ts',
    summary:
      'Five thousand palette-coloured circles in a spinning galaxy. Crowded tiles are split and drawn in chunks instead of dropping objects.',
    beyond: true,
    load: () => import('./thousands.js'),
    source: () => import('./thousands.ts?raw'),
  },
  {
    id: 'many-lights',
    title: 'Many lights',
    file: 'many-lights.ts',
    summary:
      'Sixty-four lights (32 circle lights, 32 flashlights) each casting soft shadows between the pillars.',
    beyond: true,
    load: () => import('./many-lights.js'),
    source: () => import('./many-lights.ts?raw'),
  },
  {
    id: 'thousand-lights',
    title: '1,024 lights',
    file: 'thousand-lights.ts',
    summary:
      'A thousand and twenty-four ranged circle lights over three hundred pebbles: each tile of the light pass loops only over the lights that reach it.',
    beyond: true,
    load: () => import('./thousand-lights.js'),
    source: () => import('./thousand-lights.ts?raw'),
  },
  {
    id: 'neon',
    title: 'Neon',
    file: 'neon.ts',
    summary:
      'LineLights as neon tubes and a sweeping laser; posts and a ball cast soft shadows from the whole length of every tube.',
    beyond: true,
    load: () => import('./neon.js'),
    source: () => import('./neon.ts?raw'),
  },
  {
    id: 'relief',
    title: 'Relief',
    file: 'relief.ts',
    summary:
      'Shapes shaded as 2.5D surfaces from their own distance field, no normal maps: domed planets turn their lit side to the sun, bevelled characters catch a neon bar on their edges.',
    beyond: true,
    load: () => import('./relief.js'),
    source: () => import('./relief.ts?raw'),
  },
  {
    id: 'gi-cave',
    title: 'GI: lantern cave',
    file: 'gi-cave.ts',
    summary:
      'Global illumination with radiance cascades: a swinging lantern and glowing crystals light a cave with soft shadows and warm light bounced off the rock. There are no light sources, only emissive shapes.',
    beyond: true,
    load: () => import('./gi-cave.js'),
    source: () => import('./gi-cave.ts?raw'),
  },
  {
    id: 'gi-neon-city',
    title: 'GI: neon city',
    file: 'gi-neon-city.ts',
    summary:
      'Three hundred and thirty-six emissive neon signs light a night street through the cascades, blinking freely: the frame costs the same as with ten.',
    beyond: true,
    load: () => import('./gi-neon-city.js'),
    source: () => import('./gi-neon-city.ts?raw'),
  },
  {
    id: 'custom-light',
    title: 'Custom light and shape',
    file: 'custom-light.ts',
    summary:
      'A colour-wheel light made with defineLight and a ring made with defineShape, each a few lines of GLSL; shadows come for free.',
    beyond: true,
    load: () => import('./custom-light.js'),
    source: () => import('./custom-light.ts?raw'),
  },
  {
    id: 'react',
    title: 'React scene',
    file: 'react-scene.tsx',
    summary:
      'The same renderer through react-sdf2d: shapes and lights as JSX, animated through refs in useFrame.',
    beyond: true,
    load: () => import('./react-scene.js'),
    source: () => import('./react-scene.tsx?raw'),
  },
];
