// Development: the game server (tsx watch, restarts on change) and the game client (Vite HMR) together.
// The client reaches the server through VITE_SERVER_URL; Ctrl-C stops both.
import { spawn } from 'node:child_process';

const serverPort = process.env.PORT ?? '2567';
const children = [
  spawn('pnpm', ['--filter', '@decla-red/server', 'run', 'dev', '--', '--port', serverPort], {
    stdio: 'inherit',
    env: { ...process.env, PORT: serverPort },
  }),
  spawn('pnpm', ['--filter', '@decla-red/game', 'exec', 'vite', '--host', '127.0.0.1'], {
    stdio: 'inherit',
    env: { ...process.env, VITE_SERVER_URL: `http://127.0.0.1:${serverPort}` },
  }),
];
const stop = () => {
  for (const child of children) child.kill('SIGTERM');
};
process.on('SIGINT', stop);
process.on('SIGTERM', stop);
for (const child of children) {
  child.on('exit', (code) => {
    stop();
    process.exitCode = code ?? 0;
  });
}
