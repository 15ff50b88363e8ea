import { useEffect } from 'react';
import type { Guide } from '../guides/index.js';
import { resetReady, signalReady } from '../ready.js';

/** A guide's HTML comes from our own Markdown files at build time, so injecting it is safe. */
export function GuidePage({ guide }: { guide: Guide }) {
  useEffect(() => {
    resetReady();
    signalReady();
  }, []);
  return (
    <article className="prose">
      <div dangerouslySetInnerHTML={{ __html: guide.html }} />
    </article>
  );
}
