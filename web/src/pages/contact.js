// Contact (ch. 6): the fingertip patch over the simulated F/T sensor in 3-D, the contact point
// detected from the wrench (6.14)-(6.16), the true one, and the force arrow, live.
import * as THREE from 'three';
import { on, store } from '../store.js';
import { fitToCanvas } from '../three_view.js';

export default function contact(root) {
  root.innerHTML = `<div class="card"><h3>Contact: detected contact point and force on the fingertip patch</h3>
    <canvas id="ct-canvas" data-testid="ct-canvas" style="width:100%;height:560px;display:block;border-radius:6px"></canvas>
    <p class="hint" id="ct-info">waiting for the sensor</p></div>`;
  const canvas = root.querySelector('#ct-canvas');
  const info = root.querySelector('#ct-info');
  const renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0xe9edf3);
  const camera = new THREE.PerspectiveCamera(40, 1, 0.1, 1000);
  camera.position.set(45, -55, 60);
  camera.up.set(0, 0, 1);
  camera.lookAt(0, 0, 18);
  scene.add(new THREE.AmbientLight(0xffffff, 0.6));
  const sun = new THREE.DirectionalLight(0xffffff, 1.0);
  sun.position.set(30, -40, 80);
  scene.add(sun);
  // The sensor (a short cylinder at the origin, z up) and the patch (upper hemisphere).
  const sensor = new THREE.Mesh(new THREE.CylinderGeometry(8.5, 8.5, 10, 48),
    new THREE.MeshStandardMaterial({ color: 0x9aa3b5, metalness: 0.3 }));
  sensor.rotation.x = Math.PI / 2;
  sensor.position.z = 5;
  scene.add(sensor);
  let patch = null;
  const detected = new THREE.Mesh(new THREE.SphereGeometry(0.9, 16, 16), new THREE.MeshStandardMaterial({ color: 0xdc2626 }));
  const truth = new THREE.Mesh(new THREE.SphereGeometry(0.6, 16, 16), new THREE.MeshStandardMaterial({ color: 0x15803d }));
  const arrow = new THREE.ArrowHelper(new THREE.Vector3(0, 0, -1), new THREE.Vector3(), 10, 0x1d4ed8, 3, 2);
  scene.add(detected, truth, arrow);
  const v = (a) => new THREE.Vector3(a[0], a[1], a[2]);
  const update = (c) => {
    if (!patch) {
      patch = new THREE.Mesh(new THREE.SphereGeometry(c.sphere.radius_mm, 48, 24, 0, Math.PI * 2, 0, Math.PI / 2),
        new THREE.MeshStandardMaterial({ color: 0xd9822b, transparent: true, opacity: 0.85, side: THREE.DoubleSide }));
      patch.rotation.x = Math.PI / 2; // three's sphere cap is about +y; the patch's is +z
      patch.position.copy(v(c.sphere.centre_mm));
      scene.add(patch);
    }
    // A real sensor has no truth: only the detected point is drawn.
    truth.visible = !!c.true_point_mm;
    if (c.true_point_mm) truth.position.copy(v(c.true_point_mm));
    const f = v(c.force_N);
    if (c.contact) {
      const p = v(c.point_mm);
      detected.position.copy(p);
      detected.visible = true;
      // The force presses into the patch: the arrow ends at the contact point.
      const len = 10 * f.length();
      arrow.setDirection(f.clone().normalize());
      arrow.setLength(len, 3, 2);
      arrow.position.copy(p.clone().sub(f.clone().normalize().multiplyScalar(len)));
      info.textContent = `detected (red) ${c.point_mm.map((x) => x.toFixed(2)).join(', ')} mm, ` +
        (c.true_point_mm ? `true (green) ${c.true_point_mm.map((x) => x.toFixed(2)).join(', ')} mm, error ${c.error_mm.toFixed(3)} mm, `
          : `Net F/T (${c.samples} records), `) + `|f| = ${f.length().toFixed(2)} N`;
    } else {
      detected.visible = false;
      info.textContent = c.status;
    }
  };
  let frames = 0, raf = 0;
  const off = on('contact', update);
  if (store.contact) update(store.contact);
  const loop = () => {
    raf = requestAnimationFrame(loop);
    fitToCanvas(renderer, camera, canvas);
    renderer.render(scene, camera);
    window.__contact = { frames: ++frames, drawn: !!patch };
  };
  loop();
  return { destroy() { cancelAnimationFrame(raf); off(); renderer.dispose(); } };
}
