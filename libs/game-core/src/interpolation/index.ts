export * from './snapshot-buffer.js';
