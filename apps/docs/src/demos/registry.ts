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

export const demos: readonly DemoEntry[] = [];
