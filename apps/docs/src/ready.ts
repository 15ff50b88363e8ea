/** Tells browser tests the page has drawn: `window.__ready` plus a `ready` event (see e2e fixtures). */
export function signalReady(): void {
  const w = window as unknown as { __ready?: boolean };
  if (w.__ready) return;
  w.__ready = true;
  window.dispatchEvent(new Event('ready'));
}

/** Navigating to another page starts a new wait. */
export function resetReady(): void {
  (window as unknown as { __ready?: boolean }).__ready = false;
}
