import { useEffect } from 'react';
import { demos } from '../demos/registry.js';
import intro from '../guides/home.md';
import { resetReady, signalReady } from '../ready.js';

/** Landing page: what the libraries are, then every demo as a card. */
export function HomePage() {
  useEffect(() => {
    resetReady();
    signalReady();
  }, []);
  return (
    <article className="prose">
      <div dangerouslySetInnerHTML={{ __html: intro }} />
      <h2>Demos</h2>
      <ul className="cards">
        {demos.map((d) => (
          <li key={d.id}>
            <a className="card" href={`#/demo/${d.id}`}>
              <strong>{d.title}</strong>
              <span>{d.summary}</span>
              {d.beyond ? <em>new in three-sdf2d</em> : null}
            </a>
          </li>
        ))}
      </ul>
    </article>
  );
}
