// The 3D view of the report: the GLB of `tyre shape` (inlined as base64 in #tyre-glb), drawn
// with three.js; orbit with the mouse (drag: rotate, wheel: zoom, right drag: pan). When the
// model is drawn, #status says `ok: N triangles, M drawn pixels` and carries the page layout
// (data attributes) for the browser test.
import * as THREE from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

const status = document.getElementById('status');
const canvas = document.getElementById('viewer-canvas');
const BACKGROUND = 0xf2f4f7;

function rect(el) {
  const r = el.getBoundingClientRect();
  return [r.left + window.scrollX, r.top + window.scrollY, r.width, r.height]
    .map(Math.round)
    .join(',');
}

function layout() {
  status.dataset.canvasRect = rect(canvas);
  const plots = document.querySelectorAll('figure.plot svg');
  status.dataset.plotRects = Array.from(plots, rect).join(';');
  status.dataset.pageHeight = String(Math.ceil(document.documentElement.scrollHeight));
}

function decode(base64) {
  const text = atob(base64.replace(/\s+/g, ''));
  const bytes = new Uint8Array(text.length);
  for (let i = 0; i < text.length; i++) bytes[i] = text.charCodeAt(i);
  return bytes;
}

const source = document.getElementById('tyre-glb');
if (!source) {
  layout();
  status.className = 'status';
  status.textContent = 'no model: ' + (canvas.dataset.reason || 'not available');
} else {
  const renderer = new THREE.WebGLRenderer({
    canvas,
    antialias: true,
    preserveDrawingBuffer: true,
  });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.setSize(canvas.clientWidth, canvas.clientHeight, false);
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(BACKGROUND);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x606060, 2.2));
  const sun = new THREE.DirectionalLight(0xffffff, 1.6);
  sun.position.set(1.5, 2.5, 2.0);
  scene.add(sun);
  const camera = new THREE.PerspectiveCamera(
    35, canvas.clientWidth / canvas.clientHeight, 0.005, 50);
  const controls = new OrbitControls(camera, canvas);
  const render = () => renderer.render(scene, camera);
  controls.addEventListener('change', render);

  new GLTFLoader().parse(decode(source.textContent).buffer, '', (gltf) => {
    scene.add(gltf.scene);
    const box = new THREE.Box3().setFromObject(gltf.scene);
    const centre = box.getCenter(new THREE.Vector3());
    const size = box.getSize(new THREE.Vector3()).length();
    // The ground: a grid on Y = 0 under the wheel.
    const grid = new THREE.GridHelper(size * 1.6, 16, 0x8a8f98, 0xc8ccd2);
    grid.position.set(centre.x, 0, centre.z);
    scene.add(grid);
    // A three-quarter view from ahead, on the +x2 (axle) side, slightly from above.
    camera.position.set(centre.x + 0.9 * size, centre.y + 0.45 * size, centre.z - 1.3 * size);
    camera.near = size / 100;
    camera.far = size * 20;
    camera.updateProjectionMatrix();
    controls.target.copy(centre);
    controls.update();
    render();

    let triangles = 0;
    gltf.scene.traverse((o) => {
      if (o.isMesh) {
        const g = o.geometry;
        triangles += (g.index ? g.index.count : g.attributes.position.count) / 3;
      }
    });
    // Count the pixels the model changed from the background.
    const gl = renderer.getContext();
    const w = gl.drawingBufferWidth;
    const h = gl.drawingBufferHeight;
    const pixels = new Uint8Array(w * h * 4);
    gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
    const ref = [(BACKGROUND >> 16) & 255, (BACKGROUND >> 8) & 255, BACKGROUND & 255];
    let drawn = 0;
    for (let i = 0; i < pixels.length; i += 4) {
      const d = Math.abs(pixels[i] - ref[0]) + Math.abs(pixels[i + 1] - ref[1])
        + Math.abs(pixels[i + 2] - ref[2]);
      if (d > 24) drawn += 1;
    }
    layout();
    if (status.dataset.errors) return; // keep the first error visible
    status.dataset.triangles = String(triangles);
    status.dataset.drawnPixels = String(drawn);
    status.className = 'status ok';
    status.textContent = `ok: ${triangles} triangles, ${drawn} drawn pixels`;
  }, (err) => {
    window.tyreViewerFail('cannot load the model: ' + ((err && err.message) || String(err)));
  });
}
