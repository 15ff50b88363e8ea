// sdf-2d 0.7.6 ships types that its package.json "exports" hides from TypeScript; declare what the
// benchmark uses.
declare module 'sdf-2d' {
  type Vec = number[] | Float32Array;
  interface Descriptor {
    shaderCombinationSteps: number[];
  }
  interface Drawable {
    readonly __drawable?: true;
  }
  interface Renderer {
    setViewArea(topLeft: Vec, size: Vec): void;
    setRuntimeSettings(overrides: Record<string, unknown>): void;
    addDrawable(drawable: Drawable): void;
    renderDrawables(): void;
    destroy(): void;
    readonly insights: unknown;
  }
  export function compile(
    canvas: HTMLCanvasElement,
    descriptors: Descriptor[],
    settings?: Record<string, unknown>,
  ): Promise<Renderer>;
  export function CircleFactory(color: Vec | number): {
    new (center: Vec, radius: number): Drawable;
    descriptor: Descriptor;
  };
  export class CircleLight implements Drawable {
    constructor(center: Vec, color: Vec, intensity: number);
    static descriptor: Descriptor;
  }
}
