export function NotFound({ path }: { path: string }) {
  return (
    <article className="prose">
      <h1>Not found</h1>
      <p>
        There is no page at <code>#/{path}</code>. <a href="#/">Back to the start</a>.
      </p>
    </article>
  );
}
