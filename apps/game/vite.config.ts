import react from '@vitejs/plugin-react';
import { defineConfig } from 'vite';

// `source` first so workspace packages are compiled from src (no stale dist during development).
export default defineConfig({
  base: '/',
  plugins: [react()],
  resolve: { conditions: ['source', 'module', 'browser', 'development|production'] },
  build: { target: 'es2022', chunkSizeWarningLimit: 1500 },
});
