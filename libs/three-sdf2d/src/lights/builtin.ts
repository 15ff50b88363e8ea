import type { LightDescriptor } from './descriptor.js';
import { circleLightDescriptor, flashlightDescriptor } from './lights.js';
import { directionalLightDescriptor, lineLightDescriptor, spotLightDescriptor } from './more-lights.js';

/**
 * Every built-in light type, the default of `options.lights` (one light shader handles any mix).
 * Add user types after them: `lights: [...builtinLightTypes, myLightDescriptor]`.
 */
export const builtinLightTypes: readonly LightDescriptor[] = [
  circleLightDescriptor,
  flashlightDescriptor,
  spotLightDescriptor,
  directionalLightDescriptor,
  lineLightDescriptor,
];
