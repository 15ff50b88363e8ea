import { Lobby } from '../lobby/Lobby.js';
import { GameScreen } from '../screen/GameScreen.js';
import { useGameStore } from '../store/context.js';

/** Landing page or game, by the store's screen. */
export function App() {
  const screen = useGameStore((s) => s.screen);
  return screen === 'game' ? <GameScreen /> : <Lobby />;
}
