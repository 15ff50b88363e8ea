/** Markdown guides, turned into HTML by the `docs-markdown` plugin in vite.config.ts. */
declare module '*.md' {
  const html: string;
  export default html;
}
