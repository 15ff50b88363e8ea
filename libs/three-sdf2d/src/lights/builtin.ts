import type { LightDescriptor } from './descriptor.js';
import { directionalLightDescriptor } from './directional-light.js';
import { lineLightDescriptor } from './line-light.js';
import { circleLightDescriptor, flashlightDescriptor } from './point-lights.js';
import { spotLightDescriptor } from './spot-light.js';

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
