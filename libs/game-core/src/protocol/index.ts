export * from './lobby.js';
export * from './messages.js';
export * from './validate.js';
