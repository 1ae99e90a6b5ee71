// The height map's camera: a perspective view of the ground from a point that orbits its
// centre, `yaw` degrees about the vertical and `pitch` degrees above the ground. Matrices
// are column-major Float32Arrays, as uniformMatrix4fv takes them.

const radians = (degrees) => (degrees * Math.PI) / 180;

/** The product a × b of two 4×4 column-major matrices. */
export function multiply(a, b) {
  const out = new Float32Array(16);
  for (let column = 0; column < 4; column++) {
    for (let row = 0; row < 4; row++) {
      let sum = 0;
      for (let k = 0; k < 4; k++) sum += a[k * 4 + row] * b[column * 4 + k];
      out[column * 4 + row] = sum;
    }
  }
  return out;
}

/** A perspective projection: vertical field of view in degrees, width / height, near and far planes. */
export function perspective(fov, aspect, near, far) {
  const f = 1 / Math.tan(radians(fov) / 2);
  const out = new Float32Array(16);
  out[0] = f / aspect;
  out[5] = f;
  out[10] = (far + near) / (near - far);
  out[11] = -1;
  out[14] = (2 * far * near) / (near - far);
  return out;
}

/** The view matrix of an eye at `eye` looking at `target`, y up. */
export function lookAt(eye, target) {
  const sub = (a, b) => a.map((v, i) => v - b[i]);
  const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
  const unit = (a) => a.map((v) => v / Math.hypot(...a));
  const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  const back = unit(sub(eye, target));
  const right = unit(cross([0, 1, 0], back));
  const up = cross(back, right);
  return new Float32Array([right[0], up[0], back[0], 0, right[1], up[1], back[1], 0, right[2], up[2], back[2], 0, -dot(right, eye), -dot(up, eye), -dot(back, eye), 1]);
}

/**
 * The matrix from ground coordinates (x across, y up, z towards the viewer) to clip space,
 * for a ground of half size `halfSize` seen at `yaw` and `pitch` degrees on a target of
 * aspect `aspect`, far enough away that the whole ground, and `height` above it, fits.
 */
export function orbitMatrix({ yaw, pitch }, halfSize, aspect, height = 0) {
  const reach = Math.hypot(halfSize[0], halfSize[1], height);
  const fov = 40;
  // Far enough that a sphere around the ground fits the narrower field of view.
  const narrow = Math.min(radians(fov), 2 * Math.atan(Math.tan(radians(fov) / 2) * aspect));
  const distance = reach / Math.sin(narrow / 2);
  const eye = [distance * Math.cos(radians(pitch)) * Math.sin(radians(yaw)), distance * Math.sin(radians(pitch)), distance * Math.cos(radians(pitch)) * Math.cos(radians(yaw))];
  return multiply(perspective(fov, aspect, distance / 20, distance * 3), lookAt(eye, [0, 0, 0]));
}
