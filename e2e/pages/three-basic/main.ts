// A plain three.js scene with known colours: the harness proves WebGL2 rendering and pixel read-back.
import * as THREE from 'three';

const width = 320;
const height = 200;
const renderer = new THREE.WebGLRenderer({ antialias: false });
renderer.setPixelRatio(1);
renderer.setSize(width, height);
renderer.outputColorSpace = THREE.LinearSRGBColorSpace;
document.body.appendChild(renderer.domElement);

const scene = new THREE.Scene();
scene.background = new THREE.Color(0, 0, 1);
const camera = new THREE.OrthographicCamera(0, width, height, 0, -1, 1);
// Left half red, a green square in the right half.
const red = new THREE.Mesh(
  new THREE.PlaneGeometry(width / 2, height),
  new THREE.MeshBasicMaterial({ color: 0xff0000 }),
);
red.position.set(width / 4, height / 2, 0);
const green = new THREE.Mesh(
  new THREE.PlaneGeometry(60, 60),
  new THREE.MeshBasicMaterial({ color: 0x00ff00 }),
);
green.position.set(width * 0.75, height / 2, 0);
scene.add(red, green);
renderer.render(scene, camera);

const gl = renderer.getContext();
const debugInfo = gl.getExtension('WEBGL_debug_renderer_info');
Object.assign(window, {
  __info: {
    webgl2: gl instanceof WebGL2RenderingContext,
    renderer: String(gl.getParameter(debugInfo ? debugInfo.UNMASKED_RENDERER_WEBGL : gl.RENDERER)),
  },
  __ready: true,
});
