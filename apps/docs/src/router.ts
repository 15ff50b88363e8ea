import { useEffect, useState } from 'react';

/** Hash routes (`#/guide/react`) work on any static host, including the game server's `/docs/`. */
export function currentPath(): string {
  return window.location.hash.replace(/^#\/?/, '');
}

/** The current route path, re-rendering on navigation. */
export function useRoute(): string {
  const [path, setPath] = useState(currentPath);
  useEffect(() => {
    const update = () => {
      setPath(currentPath());
      window.scrollTo(0, 0);
    };
    window.addEventListener('hashchange', update);
    return () => window.removeEventListener('hashchange', update);
  }, []);
  return path;
}

/** A positive integer search parameter (`?w=320`), or undefined. */
export function numberParam(name: string): number | undefined {
  const value = Number(new URLSearchParams(window.location.search).get(name));
  return Number.isFinite(value) && value > 0 ? Math.round(value) : undefined;
}
