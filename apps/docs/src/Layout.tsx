import type { ReactNode } from 'react';
import { demos } from './demos/registry.js';
import { guides } from './guides/index.js';

function NavLink({ to, path, children }: { to: string; path: string; children: ReactNode }) {
  return (
    <a href={`#/${to}`} aria-current={to === path ? 'page' : undefined}>
      {children}
    </a>
  );
}

/** Sidebar navigation and the page body. */
export function Layout({ path, children }: { path: string; children: ReactNode }) {
  return (
    <div className="layout">
      <nav className="sidebar" aria-label="Site">
        <a className="brand" href="#/">
          three-sdf2d
        </a>
        <h2>Guides</h2>
        {guides.map((g) => (
          <NavLink key={g.id} to={`guide/${g.id}`} path={path}>
            {g.title}
          </NavLink>
        ))}
        <h2>Demos</h2>
        {demos.map((d) => (
          <NavLink key={d.id} to={`demo/${d.id}`} path={path}>
            {d.title}
          </NavLink>
        ))}
        <h2>Reference</h2>
        <NavLink to="benchmark" path={path}>
          Benchmark
        </NavLink>
        <a href="api/index.html">API reference</a>
        <a href="../">Play decla.red</a>
      </nav>
      <main className="content">{children}</main>
    </div>
  );
}
