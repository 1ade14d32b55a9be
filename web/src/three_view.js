// Shared by the 3-D pages (Virtual Reality, Contact): keeps a three.js renderer and camera at
// the canvas's CSS size, so the view follows window resizes without stretching.
export function fitToCanvas(renderer, camera, canvas) {
  const w = canvas.clientWidth, h = canvas.clientHeight;
  if (canvas.width === w && canvas.height === h) return;
  renderer.setSize(w, h, false);
  camera.aspect = w / h;
  camera.updateProjectionMatrix();
}
