// Drag the IK target in the picture: the pointer moves it in the plane through the target
// that faces the camera (so a drag never changes its depth).
import { Plane, Raycaster, Vector2, Vector3 } from "three";

export function attachDrag(canvas, view, getTarget, setTarget) {
  const ray = new Raycaster(), plane = new Plane(), hit = new Vector3(), ndc = new Vector2();
  let dragging = false;
  const pick = (ev) => {
    const r = canvas.getBoundingClientRect();
    ndc.set(((ev.clientX - r.left) / r.width) * 2 - 1, -((ev.clientY - r.top) / r.height) * 2 + 1);
    const cam = view.camera, t = getTarget();
    const normal = new Vector3();
    cam.getWorldDirection(normal);
    plane.setFromNormalAndCoplanarPoint(normal, new Vector3(t[0], t[1], t[2]));
    ray.setFromCamera(ndc, cam);
    return ray.ray.intersectPlane(plane, hit) ? [hit.x, hit.y, hit.z] : null;
  };
  canvas.addEventListener("pointerdown", (ev) => { dragging = true; canvas.setPointerCapture(ev.pointerId); const p = pick(ev); if (p) setTarget(p); });
  canvas.addEventListener("pointermove", (ev) => { if (!dragging) return; const p = pick(ev); if (p) setTarget(p); });
  const stop = () => { dragging = false; };
  canvas.addEventListener("pointerup", stop);
  canvas.addEventListener("pointercancel", stop);
}
