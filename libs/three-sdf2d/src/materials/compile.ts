import {
  BufferGeometry,
  Float32BufferAttribute,
  type Material,
  Mesh,
  OrthographicCamera,
  Scene,
  type WebGLRenderer,
  type WebGLRenderTarget,
} from 'three';

// FullScreenQuad keeps its mesh private, and compileAsync wants a scene: meshes over the same
// triangle (position and uv, like three's) give the programs FullScreenQuad draws with.
const triangle = new BufferGeometry();
triangle.setAttribute('position', new Float32BufferAttribute([-1, 3, 0, -1, -1, 0, 3, -1, 0], 3));
triangle.setAttribute('uv', new Float32BufferAttribute([0, 2, 0, 0, 2, 0], 2));
const camera = new OrthographicCamera(-1, 1, 1, -1, 0, 1);

/**
 * Compiles `materials` as FullScreenQuad would draw them into `target`, in parallel where the
 * browser offers KHR_parallel_shader_compile (three's `compileAsync`).
 */
export function compileMaterials(
  renderer: WebGLRenderer,
  materials: Iterable<Material>,
  target: WebGLRenderTarget | null,
): Promise<unknown> {
  const scene = new Scene();
  for (const m of materials) {
    const mesh = new Mesh(triangle, m);
    mesh.frustumCulled = false;
    scene.add(mesh);
  }
  const previous = renderer.getRenderTarget();
  renderer.setRenderTarget(target);
  const done = renderer.compileAsync(scene, camera);
  renderer.setRenderTarget(previous);
  return done;
}
