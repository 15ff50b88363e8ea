import { StrictMode } from 'react';
import { createRoot } from 'react-dom/client';

function App() {
  return <h1>three-sdf2d</h1>;
}

createRoot(document.getElementById('root')!).render(
  <StrictMode>
    <App />
  </StrictMode>,
);
