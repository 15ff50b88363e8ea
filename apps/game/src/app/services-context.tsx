import { createContext, type ReactNode, useContext } from 'react';
import { StoreProvider } from '../store/context.js';
import type { Services } from './services.js';

const ServicesContext = createContext<Services | null>(null);

export function ServicesProvider({ services, children }: { services: Services; children: ReactNode }) {
  return (
    <ServicesContext.Provider value={services}>
      <StoreProvider store={services.store}>{children}</StoreProvider>
    </ServicesContext.Provider>
  );
}

export function useServices(): Services {
  const services = useContext(ServicesContext);
  if (!services) throw new Error('decla.red: useServices needs a <ServicesProvider> above it');
  return services;
}
