export * from './entities.js';
export * from './game-state.js';
export * from './planet-shape.js';
