export function BenchmarkPage() {
  return <h1>Benchmark</h1>;
}
