export * from './planet.js';
export * from './shapes.js';
