// The README's example, verbatim but for the ready flag at the end (e2e/tests/readme-three.spec.ts).
import * as THREE from 'three';
import { Circle, CircleLight, Flashlight, RotatedRectangle, SdfRenderer } from 'three-sdf2d';

const renderer = new THREE.WebGLRenderer();
renderer.setSize(800, 450);
document.body.appendChild(renderer.domElement);

const sdf = new SdfRenderer(renderer, { settings: { backgroundColor: new THREE.Color(0.9, 0.9, 0.95) } });
// World units, y up: the view shows the rectangle (0, 0)–(800, 450).
sdf.setViewArea(new THREE.Vector2(0, 0), new THREE.Vector2(800, 450));

const ball = new Circle(new THREE.Vector2(300, 220), 60, { color: '#d15652' });
sdf.add(
  ball,
  new RotatedRectangle(new THREE.Vector2(520, 200), new THREE.Vector2(160, 40), 0.4, { color: '#4069a5' }),
  new CircleLight(new THREE.Vector2(150, 380), new THREE.Color(1, 0.9, 0.7), 600),
  new Flashlight(
    new THREE.Vector2(700, 400),
    new THREE.Color(0.6, 0.8, 1),
    800,
    new THREE.Vector2(-1, -1).normalize(),
  ),
);

await sdf.compile(); // shader variants compile in parallel, so the first frames don't stall
renderer.setAnimationLoop((time) => {
  ball.center.x = 400 + 200 * Math.sin(time / 1000); // shapes are plain objects: mutate them
  sdf.render();
});
Object.assign(window, { __ready: true });
