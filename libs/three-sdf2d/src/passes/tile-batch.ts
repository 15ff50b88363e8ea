import {
  BufferAttribute,
  DynamicDrawUsage,
  InstancedBufferAttribute,
  InstancedBufferGeometry,
  type Material,
  Mesh,
  OrthographicCamera,
  type WebGLRenderer,
} from 'three';

const camera = new OrthographicCamera(-1, 1, 1, -1, 0, 1);

/**
 * The tiles one distance variant draws in a frame, as one instanced draw of a unit quad: per
 * instance the tile's rectangle (NDC) and its block in the object texture with its solid flag.
 * Instance data is uploaded only where it changed since the last frame.
 */
export class TileBatch {
  /** Instances pushed this frame. */
  count = 0;
  /** Bytes the last {@link draw} uploaded. */
  uploadedBytes = 0;
  private geometry!: InstancedBufferGeometry;
  private rects!: InstancedBufferAttribute;
  private blocks!: InstancedBufferAttribute;
  private readonly mesh: Mesh;
  /** Some instance value differs from what the GPU holds. */
  private dirty = true;
  private uploadedCount = 0;

  constructor(material: Material, capacity = 64) {
    this.mesh = new Mesh(undefined, material);
    this.mesh.frustumCulled = false;
    this.allocate(capacity);
  }

  begin(): void {
    this.count = 0;
  }

  /** Adds one tile: NDC rectangle, first texel of its block, starts from solid wall. */
  push(x0: number, y0: number, x1: number, y1: number, block: number, solid: boolean): void {
    if (this.count === this.rects.count) this.allocate(this.count * 2);
    const r = this.rects.array as Float32Array;
    const b = this.blocks.array as Float32Array;
    const i = this.count++;
    this.set(r, 4 * i, x0);
    this.set(r, 4 * i + 1, y0);
    this.set(r, 4 * i + 2, x1);
    this.set(r, 4 * i + 3, y1);
    this.set(b, 2 * i, block);
    this.set(b, 2 * i + 1, solid ? 1 : 0);
  }

  /** Draws the frame's instances (nothing when none were pushed). */
  draw(renderer: WebGLRenderer): void {
    this.uploadedBytes = 0;
    if (this.count === 0) return;
    if (this.dirty || this.count > this.uploadedCount) {
      for (const a of [this.rects, this.blocks]) {
        a.clearUpdateRanges();
        a.addUpdateRange(0, this.count * a.itemSize);
        a.needsUpdate = true;
        this.uploadedBytes += this.count * a.itemSize * 4;
      }
      this.dirty = false;
      this.uploadedCount = this.count;
    }
    this.geometry.instanceCount = this.count;
    renderer.render(this.mesh, camera);
  }

  dispose(): void {
    this.geometry.dispose();
  }

  private set(array: Float32Array, i: number, value: number): void {
    // Compared as stored: a float64 rectangle edge never equals its float32 copy.
    const stored = Math.fround(value);
    if (array[i] === stored) return;
    array[i] = stored;
    this.dirty = true;
  }

  private allocate(capacity: number): void {
    const geometry = new InstancedBufferGeometry();
    geometry.setAttribute(
      'position',
      new BufferAttribute(new Float32Array([0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0]), 3),
    );
    geometry.setIndex([0, 1, 2, 0, 2, 3]);
    const rects = new InstancedBufferAttribute(new Float32Array(capacity * 4), 4);
    const blocks = new InstancedBufferAttribute(new Float32Array(capacity * 2), 2);
    if (this.geometry) {
      rects.array.set(this.rects.array);
      blocks.array.set(this.blocks.array);
      this.geometry.dispose();
    }
    for (const a of [rects, blocks]) a.setUsage(DynamicDrawUsage);
    geometry.setAttribute('a_rect', rects);
    geometry.setAttribute('a_block', blocks);
    this.geometry = geometry;
    this.rects = rects;
    this.blocks = blocks;
    this.mesh.geometry = geometry;
    this.dirty = true;
    this.uploadedCount = 0;
  }
}
