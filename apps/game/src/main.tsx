import { StrictMode } from 'react';
import { createRoot } from 'react-dom/client';
import { App } from './app/App.js';
import { createServices } from './app/services.js';
import { ServicesProvider } from './app/services-context.js';
import { installTestHook } from './app/test-hook.js';
import './styles.css';
import { applyPaletteToCss } from './world/palette.js';

const services = createServices(
  window.location.href,
  import.meta.env['VITE_SERVER_URL'] as string | undefined,
);
installTestHook(services);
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
