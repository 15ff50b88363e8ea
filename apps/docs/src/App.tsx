import { BenchmarkPage } from './benchmark/BenchmarkPage.js';
import { demos } from './demos/registry.js';
import { guides } from './guides/index.js';
import { Layout } from './Layout.js';
import { DemoPage } from './pages/DemoPage.js';
import { GuidePage } from './pages/GuidePage.js';
import { HomePage } from './pages/HomePage.js';
import { NotFound } from './pages/NotFound.js';
import { useRoute } from './router.js';

function page(path: string) {
  if (path === '') return <HomePage />;
  if (path === 'benchmark') return <BenchmarkPage />;
  const [kind, id] = path.split('/');
  if (kind === 'guide') {
    const guide = guides.find((g) => g.id === id);
    if (guide) return <GuidePage guide={guide} />;
  }
  if (kind === 'demo') {
    const demo = demos.find((d) => d.id === id);
    // The key remounts the page so one demo is fully disposed before the next starts.
    if (demo) return <DemoPage key={demo.id} demo={demo} />;
  }
  return <NotFound path={path} />;
}

export function App() {
  const path = useRoute();
  return <Layout path={path}>{page(path)}</Layout>;
}
