export * from './lobby.js';
export * from './messages.js';
export * from './schemas.js';
export * from './validate.js';
