export * from './interpolation/index.js';
export * from './protocol/index.js';
export * from './rules/constants.js';
export * from './schema/index.js';
export * from './sdf/index.js';
export * from './sim/index.js';
