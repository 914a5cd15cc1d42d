// The 3D view of the report: the GLB of `tyre shape` (inlined as base64 in #tyre-glb), drawn
// with three.js; orbit with the mouse (drag: rotate, wheel: zoom, right drag: pan). When the
// model is drawn, #status says `ok: N triangles, M drawn pixels` and carries the page layout
// (data attributes) for the browser test.
//
// The undeformed tyre is drawn after the deformed one, transparent, without writing depth and
// pushed back by a polygon offset, so that where the two surfaces coincide the deformed one
// wins (no z-fighting); #show-undeformed toggles it.
//
// For the browser test the page's query string may ask for a known camera and a hidden tyre:
// `?camera=side` looks along the axle from the +x2 side at the wheel centre (the centre of the
// undeformed torus), from the distance at which the undeformed tread circle spans SIDE_FILL of
// the canvas height; `&hide=tyre` draws the same view without the tyre (the grid alone).
import * as THREE from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

const status = document.getElementById('status');
const canvas = document.getElementById('viewer-canvas');
const BACKGROUND = 0xf2f4f7;
// Vertical field of view, degrees, and the tread circle's share of the height in `?camera=side`.
const FOV_DEG = 35;
const SIDE_FILL = 0.7;
const query = new URLSearchParams(window.location.search);
const sideCamera = query.get('camera') === 'side';
const hideTyre = query.get('hide') === 'tyre';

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
  const bar = document.getElementById('colour-bar-gradient');
  if (bar) status.dataset.colourBarRect = rect(bar);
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
    FOV_DEG, canvas.clientWidth / canvas.clientHeight, 0.005, 50);
  const controls = new OrbitControls(camera, canvas);
  const render = () => renderer.render(scene, camera);
  controls.addEventListener('change', render);

  new GLTFLoader().parse(decode(source.textContent).buffer, '', (gltf) => {
    scene.add(gltf.scene);
    const box = new THREE.Box3().setFromObject(gltf.scene);
    const centre = box.getCenter(new THREE.Vector3());
    const size = box.getSize(new THREE.Vector3()).length();
    const undeformed = [];
    gltf.scene.traverse((o) => {
      if (o.isMesh && o.material.name === 'undeformed') undeformed.push(o);
    });
    for (const m of undeformed) {
      m.material.depthWrite = false;
      m.material.polygonOffset = true;
      m.material.polygonOffsetFactor = 2;
      m.material.polygonOffsetUnits = 4;
      m.renderOrder = 1;
    }
    const toggle = document.getElementById('show-undeformed');
    if (toggle) {
      toggle.addEventListener('change', () => {
        for (const m of undeformed) m.visible = toggle.checked;
        render();
      });
    }
    // The ground: a grid on Y = 0 under the wheel.
    const grid = new THREE.GridHelper(size * 1.6, 16, 0x8a8f98, 0xc8ccd2);
    grid.position.set(centre.x, 0, centre.z);
    scene.add(grid);
    // The wheel centre and tread radius: from the undeformed torus (symmetric about them).
    const rest = new THREE.Box3();
    for (const m of undeformed) rest.expandByObject(m);
    const wheel = rest.isEmpty() ? centre : rest.getCenter(new THREE.Vector3());
    const tread = rest.isEmpty() ? 0 : 0.5 * (rest.max.y - rest.min.y);
    if (sideCamera) {
      // Along the axle from the +x2 side (glTF −Z).
      const fit = tread / Math.tan(THREE.MathUtils.degToRad(FOV_DEG / 2)) / SIDE_FILL;
      camera.position.set(wheel.x, wheel.y, wheel.z - fit);
      controls.target.copy(wheel);
    } else {
      // A three-quarter view from ahead, on the +x2 (axle) side, slightly from above.
      camera.position.set(centre.x + 0.9 * size, centre.y + 0.45 * size, centre.z - 1.3 * size);
      controls.target.copy(centre);
    }
    camera.near = size / 100;
    camera.far = size * 20;
    camera.updateProjectionMatrix();
    controls.update();
    if (hideTyre) gltf.scene.visible = false;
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
