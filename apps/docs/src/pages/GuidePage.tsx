import { useEffect } from 'react';
import { type Guide, guides } from '../guides/index.js';
import { resetReady, signalReady } from '../ready.js';

/** A guide's HTML comes from our own Markdown files at build time, so injecting it is safe. */
export function GuidePage({ guide }: { guide: Guide }) {
  useEffect(() => {
    resetReady();
    signalReady();
  }, []);
  const index = guides.indexOf(guide);
  const previous = guides[index - 1];
  const next = guides[index + 1];
  return (
    <article className="prose">
      <div dangerouslySetInnerHTML={{ __html: guide.html }} />
      <nav className="pager" aria-label="Guides">
        {previous ? <a href={`#/guide/${previous.id}`}>← {previous.title}</a> : <span />}
        {next ? <a href={`#/guide/${next.id}`}>{next.title} →</a> : <span />}
      </nav>
    </article>
  );
}
