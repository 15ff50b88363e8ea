import react from '@vitejs/plugin-react';
import { marked } from 'marked';
import { defineConfig, type Plugin } from 'vite';

/** Turns `import html from './guide.md'` into an HTML string at build time, so no parser ships. */
function markdown(): Plugin {
  return {
    name: 'docs-markdown',
    transform(code, id) {
      if (!id.endsWith('.md')) return null;
      const html = marked.parse(code, { async: false, gfm: true });
      return { code: `export default ${JSON.stringify(html)};`, map: null };
    },
  };
}

export default defineConfig({
  base: '/docs/',
  plugins: [markdown(), react()],
  resolve: { conditions: ['source', 'module', 'browser', 'development|production'] },
  // TypeDoc writes dist/api after this build; keep the folder small and predictable.
  build: { outDir: 'dist', emptyOutDir: true, chunkSizeWarningLimit: 1200 },
});
