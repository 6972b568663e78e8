// Small column-major 4×4 matrix helpers. World axes are AC's: x east, y north, z up.
export function forward(yawDeg, pitchDeg) {
  const y = yawDeg * Math.PI / 180, p = pitchDeg * Math.PI / 180;
  return [Math.sin(y) * Math.cos(p), Math.cos(y) * Math.cos(p), Math.sin(p)];
}

export function basis(yawDeg, pitchDeg) {
  const f = forward(yawDeg, pitchDeg);
  let r = [f[1], -f[0], 0];
  const len = Math.hypot(r[0], r[1]);
  r = len < 1e-6 ? [1, 0, 0] : [r[0] / len, r[1] / len, 0];
  const u = [r[1] * f[2] - r[2] * f[1], r[2] * f[0] - r[0] * f[2], r[0] * f[1] - r[1] * f[0]];
  return { f, r, u };
}

/** World (camera landblock frame) → eye space: x right, y up, looking down −z. */
export function viewMatrix(eye, yawDeg, pitchDeg) {
  const { f, r, u } = basis(yawDeg, pitchDeg);
  const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  return new Float32Array([
    r[0], u[0], -f[0], 0,
    r[1], u[1], -f[1], 0,
    r[2], u[2], -f[2], 0,
    -dot(r, eye), -dot(u, eye), dot(f, eye), 1,
  ]);
}

export function perspective(fovYDeg, aspect, near, far) {
  const t = 1 / Math.tan(fovYDeg * Math.PI / 360);
  return new Float32Array([
    t / aspect, 0, 0, 0,
    0, t, 0, 0,
    0, 0, (far + near) / (near - far), -1,
    0, 0, 2 * far * near / (near - far), 0,
  ]);
}

export function multiply(a, b) {
  const out = new Float32Array(16);
  for (let c = 0; c < 4; c++)
    for (let r = 0; r < 4; r++) {
      let s = 0;
      for (let k = 0; k < 4; k++) s += a[k * 4 + r] * b[c * 4 + k];
      out[c * 4 + r] = s;
    }
  return out;
}

/** A frame (origin, quaternion x y z w) with a uniform scale, plus a translation (landblock offset). */
export function modelMatrix(origin, q, scale = 1, offset = [0, 0, 0]) {
  const [x, y, z, w] = q;
  const xx = x * x, yy = y * y, zz = z * z, xy = x * y, xz = x * z, yz = y * z, wx = w * x, wy = w * y, wz = w * z;
  const s = scale;
  return new Float32Array([
    (1 - 2 * (yy + zz)) * s, 2 * (xy + wz) * s, 2 * (xz - wy) * s, 0,
    2 * (xy - wz) * s, (1 - 2 * (xx + zz)) * s, 2 * (yz + wx) * s, 0,
    2 * (xz + wy) * s, 2 * (yz - wx) * s, (1 - 2 * (xx + yy)) * s, 0,
    origin[0] + offset[0], origin[1] + offset[1], origin[2] + offset[2], 1,
  ]);
}

/** A frame combined with a child frame (retail AFrame::Combine): parent ∘ child. */
export function combine(parent, child) {
  const rotated = rotate(parent.orientation, child.origin);
  return {
    origin: [parent.origin[0] + rotated[0], parent.origin[1] + rotated[1], parent.origin[2] + rotated[2]],
    orientation: qmul(parent.orientation, child.orientation),
  };
}

export function qmul(a, b) {
  const [ax, ay, az, aw] = a, [bx, by, bz, bw] = b;
  return [aw * bx + ax * bw + ay * bz - az * by, aw * by - ax * bz + ay * bw + az * bx, aw * bz + ax * by - ay * bx + az * bw, aw * bw - ax * bx - ay * by - az * bz];
}

export function rotate(q, v) {
  const m = modelMatrix([0, 0, 0], q);
  return [m[0] * v[0] + m[4] * v[1] + m[8] * v[2], m[1] * v[0] + m[5] * v[1] + m[9] * v[2], m[2] * v[0] + m[6] * v[1] + m[10] * v[2]];
}

/** A quaternion turning about z so that model +y faces the heading (0 north, 90 east). */
export function headingQuat(yawDeg) {
  const a = -yawDeg * Math.PI / 360;
  return [0, 0, Math.sin(a), Math.cos(a)];
}

/** Offset of landblock `lb` relative to the camera's landblock `camLb`, in metres. */
export function blockOffset(lb, camLb) {
  return [((lb >> 8) - (camLb >> 8)) * 192, ((lb & 0xff) - (camLb & 0xff)) * 192, 0];
}
