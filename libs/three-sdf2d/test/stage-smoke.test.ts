import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { webglBackend } from '../src/backend.js';

// Like react-sdf2d's "every built-in shape has a component": a stage added to the backend seam
// without a smoke test in e2e/tests/sdf-stages.spec.ts fails here.
const spec = readFileSync(resolve(import.meta.dirname, '../../../e2e/tests/sdf-stages.spec.ts'), 'utf8');

describe('stage smoke tests', () => {
  const factories = Object.keys(webglBackend).filter((k) => k.startsWith('create'));

  it('the backend makes (at least) the four stages of the frame', () => {
    expect(factories).toEqual(
      expect.arrayContaining(['createField', 'createGi', 'createLightSums', 'createShading']),
    );
  });

  it.each(factories)('%s has a smoke test in e2e/tests/sdf-stages.spec.ts', (factory) => {
    expect(spec).toMatch(new RegExp(`test\\(\\s*'stage ${factory} `));
  });
});
