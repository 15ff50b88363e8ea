import { StrictMode } from 'react';
import { createRoot } from 'react-dom/client';
import { App } from './app/App.js';
import { createServices } from './app/services.js';
import { ServicesProvider } from './app/services-context.js';
import { createDebugHandle, debugRequested } from './debug/debug-handle.js';
import './styles.css';
import { applyPaletteToCss } from './world/palette.js';

const services = createServices(
  window.location.href,
  import.meta.env['VITE_SERVER_URL'] as string | undefined,
);
if (debugRequested(window.location.href, safeLocalStorage())) {
  (window as unknown as { __game: unknown }).__game = createDebugHandle(services);
}
applyPaletteToCss(document.documentElement.style);

const root = document.getElementById('root');
if (!root) throw new Error('decla.red: #root is missing from index.html');
createRoot(root).render(
  <StrictMode>
    <ServicesProvider services={services}>
      <App />
    </ServicesProvider>
  </StrictMode>,
);

function safeLocalStorage(): Storage | null {
  try {
    return window.localStorage;
  } catch {
    return null;
  }
}
