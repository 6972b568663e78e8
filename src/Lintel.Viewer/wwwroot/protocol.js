// The binary frame message (docs/viewer-protocol.md), decoded into plain objects.
export const STEP_LANDSCAPE = 0, STEP_CLEAR_DEPTH = 1, STEP_CELL = 2;
const NDC = 32767;

export function hex(id, digits = 8) {
  return '0x' + (id >>> 0).toString(16).toUpperCase().padStart(digits, '0');
}

export function decodeFrame(buffer) {
  const v = new DataView(buffer);
  let o = 0;
  const u8 = () => v.getUint8(o++);
  const u16 = () => { const x = v.getUint16(o, true); o += 2; return x; };
  const i16 = () => { const x = v.getInt16(o, true); o += 2; return x; };
  const u32 = () => { const x = v.getUint32(o, true); o += 4; return x; };
  const f32 = () => { const x = v.getFloat32(o, true); o += 4; return x; };
  const v3 = () => [f32(), f32(), f32()];
  if (u8() !== 1) throw new Error('not a frame message');
  const version = u8();
  if (version !== 2) throw new Error(`frame format ${version}; this page reads 2`);
  const flags = u16();
  const f = {
    landscapeDrawn: (flags & 1) !== 0, onWalkable: (flags & 2) !== 0, inContact: (flags & 4) !== 0, charging: (flags & 8) !== 0,
    tick: u32(), cell: u32(), position: v3(), yaw: f32(), pviewNs: u32(), eyeCell: u32(), jumpCharge: u8() / 255,
    camera: { landblock: u16(), eye: v3(), yaw: f32(), pitch: f32(), fov: f32() },
    cellsVisited: u16(), portalsTested: u16(), steps: [],
  };
  const count = u16();
  for (let s = 0; s < count; s++) {
    const kind = u8();
    const step = { kind, cell: kind === STEP_CELL ? u32() : 0, polygons: [], statics: [], bodies: [] };
    const polys = u8();
    for (let p = 0; p < polys; p++) {
      const n = u8();
      const poly = new Float32Array(n * 2);
      for (let i = 0; i < n * 2; i++) poly[i] = i16() / NDC;
      step.polygons.push(poly);
    }
    if (kind !== STEP_CLEAR_DEPTH) {
      const runs = u8();
      for (let r = 0; r < runs; r++) step.statics.push(kind === STEP_LANDSCAPE ? { landblock: u16(), count: u16() } : { landblock: step.cell >>> 16, count: u16() });
      const bodies = u8();
      for (let b = 0; b < bodies; b++) step.bodies.push({ id: u16(), landblock: u16(), position: v3(), yaw: f32() });
    }
    f.steps.push(step);
  }
  if (o !== buffer.byteLength) throw new Error(`frame has ${buffer.byteLength - o} trailing bytes`);
  return f;
}
