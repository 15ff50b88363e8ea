import { Mesh, OrthographicCamera, PlaneGeometry, type ShaderMaterial, type WebGLRenderer } from 'three';

/** One quad mesh + camera reused for every full-screen or tile draw (no allocation per draw). */
export class QuadDrawer {
  readonly geometry = new PlaneGeometry(2, 2);
  readonly mesh: Mesh;
  readonly camera = new OrthographicCamera(-1, 1, 1, -1, 0, 1);
  draws = 0;

  constructor(material: ShaderMaterial) {
    this.mesh = new Mesh(this.geometry, material);
    this.mesh.frustumCulled = false;
    this.mesh.matrixAutoUpdate = false;
  }

  draw(renderer: WebGLRenderer, material: ShaderMaterial): void {
    this.mesh.material = material;
    material.uniformsNeedUpdate = true;
    renderer.render(this.mesh, this.camera);
    this.draws++;
  }

  dispose(): void {
    this.geometry.dispose();
  }
}
