/** A source listing. Plain text on purpose: it is the exact file that runs, shown as written. */
export function CodeBlock({ code, language, title }: { code: string; language: string; title?: string }) {
  return (
    <section className="code" aria-label={title ?? 'source'}>
      {title ? <div className="code-title">{title}</div> : null}
      <pre>
        <code className={`language-${language}`}>{code || 'loading…'}</code>
      </pre>
    </section>
  );
}
