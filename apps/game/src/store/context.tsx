import { createContext, type ReactNode, useContext } from 'react';
import { useStore } from 'zustand';
import type { GameStore, GameStoreActions, GameStoreState } from './game-store.js';

const StoreContext = createContext<GameStore | null>(null);

export function StoreProvider({ store, children }: { store: GameStore; children: ReactNode }) {
  return <StoreContext.Provider value={store}>{children}</StoreContext.Provider>;
}

/** The store itself, for transient reads and subscriptions outside render. */
export function useGameStoreApi(): GameStore {
  const store = useContext(StoreContext);
  if (!store) throw new Error('decla.red: useGameStore needs a <StoreProvider> above it');
  return store;
}

/** Subscribes to one slice; the component re-renders only when that slice changes. */
export function useGameStore<T>(selector: (state: GameStoreState & GameStoreActions) => T): T {
  return useStore(useGameStoreApi(), selector);
}
