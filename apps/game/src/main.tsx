import { StrictMode } from 'react';
import { createRoot } from 'react-dom/client';

function App() {
  return <h1>decla.red</h1>;
}

createRoot(document.getElementById('root')!).render(
  <StrictMode>
    <App />
  </StrictMode>,
);
