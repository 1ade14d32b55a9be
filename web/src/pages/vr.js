// Virtual Reality (ch. 4.1.4.1, figs. 4.9-4.11): the indented fabric as nested truncated
// cones; the server sends R, r* = sqrt(C_area / pi), i and h = R i / (R - r*) of (4.2)-(4.6).
import * as THREE from 'three';
import { send, store } from '../store.js';
import { fitToCanvas } from '../three_view.js';

export default function vr(root) {
  root.innerHTML = `<div class="card"><h3>Virtual Reality: indentation as nested truncated cones (4.2)–(4.6)</h3>
    <div class="row"><button class="primary" data-testid="vr-press">Simulated press</button>
      <span class="hint">the finger presses to 3.5 N, three times</span></div>
    <canvas id="vr-canvas" data-testid="vr-canvas"></canvas>
    <p class="hint" id="vr-info">waiting for contact: press on the Measurement page</p></div>`;
  root.querySelector('[data-testid=vr-press]').onclick = () => send({ type: 'press', force_N: 3.5, count: 3 });
  const canvas = root.querySelector('#vr-canvas');
  const info = root.querySelector('#vr-info');
  const renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0xe9edf3);
  const camera = new THREE.PerspectiveCamera(40, 1, 0.1, 1000);
  camera.position.set(0, 30, 60);
  camera.lookAt(0, -6, 0);
  scene.add(new THREE.AmbientLight(0xffffff, 0.55));
  const sun = new THREE.DirectionalLight(0xffffff, 1.1);
  sun.position.set(30, 60, 40);
  scene.add(sun);
  const fabric = new THREE.Group();
  scene.add(fabric);
  const grid = new THREE.PolarGridHelper(30, 12, 6, 48, 0x9aa3b5, 0xc3c9d4);
  grid.position.y = -30; // a floor below the deepest indentation
  scene.add(grid);

  let frames = 0, raf = 0, drawnCones = -1, lastKey = '';
  const rebuild = () => {
    const cones = store.cones, cur = store.cone || cones[cones.length - 1];
    const key = cones.length + ':' + (cur ? cur.i_mm.toFixed(2) + cur.r_mm.toFixed(2) : 'none');
    if (key === lastKey) return;
    lastKey = key;
    for (const c of [...fabric.children]) { fabric.remove(c); c.geometry.dispose(); c.material.dispose(); }
    const R = store.hello ? (store.hello.device ? store.hello.device.cone_top_radius_mm : store.hello.fyd2.half_length_mm) : 20;
    // The fabric's top base (z = 0) around the indentation.
    const ring = new THREE.Mesh(new THREE.RingGeometry(R, R * 1.4, 64),
      new THREE.MeshStandardMaterial({ color: 0xb7c4d9, side: THREE.DoubleSide }));
    ring.rotation.x = -Math.PI / 2;
    fabric.add(ring);
    const list = cur ? [...cones.slice(0, -1), cur] : [];
    list.forEach((c, k) => {
      const latest = k === list.length - 1;
      // Lateral surface of the truncated cone: top radius R at y = 0, contact radius r* at y = -i.
      const g = new THREE.CylinderGeometry(c.R_mm, c.r_mm, c.i_mm, 64, 6, true);
      const m = latest
        ? new THREE.MeshStandardMaterial({ color: 0xd9822b, side: THREE.DoubleSide, roughness: 0.8 })
        : new THREE.MeshBasicMaterial({ color: 0x3b4a6b, wireframe: true, transparent: true, opacity: 0.12 });
      const mesh = new THREE.Mesh(g, m);
      mesh.position.y = -c.i_mm / 2;
      fabric.add(mesh);
      if (latest) {
        const disc = new THREE.Mesh(new THREE.CircleGeometry(c.r_mm, 48),
          new THREE.MeshStandardMaterial({ color: 0xc0392b, side: THREE.DoubleSide }));
        disc.rotation.x = -Math.PI / 2;
        disc.position.y = -c.i_mm;
        fabric.add(disc);
      }
    });
    drawnCones = list.length;
    info.textContent = cur
      ? (store.cone ? 'live: ' : 'last contact: ') + `R = ${cur.R_mm.toFixed(1)} mm, r* = ${cur.r_mm.toFixed(2)} mm, i = ${cur.i_mm.toFixed(2)} mm, h = ${cur.h_mm.toFixed(2)} mm · ${list.length} nested cones`
      : 'no contact';
  };
  const loop = () => {
    raf = requestAnimationFrame(loop);
    fitToCanvas(renderer, camera, canvas);
    rebuild();
    fabric.rotation.y += 0.003;
    renderer.render(scene, camera);
    frames++;
    window.__vr = { frames, cones: drawnCones };
  };
  loop();
  return {
    destroy() {
      cancelAnimationFrame(raf);
      renderer.dispose();
    },
  };
}
