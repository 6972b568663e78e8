// The WebGL2 renderer: executes a frame plan step by step, each step clipped exactly to its region with the
// stencil buffer (the region's convex polygons are written as stencil value k, then the step draws where the
// stencil equals k). A depth-clear step writes far depth inside its region only. Objects are drawn in their
// cell's step, so they are clipped like the cell. Nothing is drawn that the plan does not name.
import { STEP_CELL, STEP_CLEAR_DEPTH, STEP_LANDSCAPE, hex } from './protocol.js';
import { basis, blockOffset, combine, headingQuat, modelMatrix, multiply, perspective, viewMatrix } from './math.js';

const MESH_VS = `#version 300 es
layout(location = 0) in vec3 aPos;
layout(location = 1) in vec2 aUv;
uniform mat4 uModel, uViewProj;
out vec2 vUv; out vec3 vWorld;
void main() { vec4 w = uModel * vec4(aPos, 1.0); vWorld = w.xyz; vUv = aUv; gl_Position = uViewProj * w; }`;
const MESH_FS = `#version 300 es
precision highp float;
in vec2 vUv; in vec3 vWorld;
uniform sampler2D uTex; uniform bool uHasTex; uniform vec4 uColor; uniform bool uAlphaTest; uniform bool uLit; uniform vec3 uLight; uniform vec4 uSource;
out vec4 outColor;
void main() {
  if (uSource.a > 0.0) { outColor = uSource; return; }
  vec4 c = uHasTex ? texture(uTex, vUv) * vec4(1.0, 1.0, 1.0, uColor.a) : uColor;
  if (uAlphaTest && c.a < 0.5) discard;
  vec3 n = normalize(cross(dFdx(vWorld), dFdy(vWorld)));
  float s = uLit ? 0.55 + 0.45 * abs(dot(n, uLight)) : 1.0;
  outColor = vec4(c.rgb * s, c.a);
}`;
const TERRAIN_VS = `#version 300 es
layout(location = 0) in vec3 aPos;
layout(location = 1) in vec2 aUv;
layout(location = 2) in vec3 aColor;
layout(location = 3) in uvec4 aLayers;
layout(location = 4) in uvec4 aAlphas;
layout(location = 5) in uvec4 aRots;
layout(location = 6) in vec3 aNormal;
uniform mat4 uModel, uViewProj;
out vec2 vUv; out vec3 vColor; out vec3 vWorld; out vec3 vNormal;
flat out uvec4 vLayers; flat out uvec4 vAlphas; flat out uvec4 vRots;
void main() { vec4 w = uModel * vec4(aPos, 1.0); vWorld = w.xyz; vUv = aUv; vColor = aColor; vNormal = aNormal; vLayers = aLayers; vAlphas = aAlphas; vRots = aRots; gl_Position = uViewProj * w; }`;
// Retail TexMerge, per pixel: the base texture, then each overlay through its rotated alpha map keeping
// W(a) = (a + (a > 128)) / 256 of what lies under it; then the road overlays. 255 marks an unused slot.
const TERRAIN_FS = `#version 300 es
precision highp float;
precision highp sampler2DArray;
in vec2 vUv; in vec3 vColor; in vec3 vWorld; in vec3 vNormal;
flat in uvec4 vLayers; flat in uvec4 vAlphas; flat in uvec4 vRots;
uniform bool uTextured; uniform sampler2DArray uTerrain; uniform sampler2DArray uAlpha; uniform float uTiling[33]; uniform vec3 uLight; uniform vec4 uSource;
out vec4 outColor;
vec2 rot(uint r, vec2 uv) { return r == 0u ? uv : r == 1u ? vec2(1.0 - uv.y, uv.x) : r == 2u ? vec2(1.0 - uv.x, 1.0 - uv.y) : vec2(uv.y, 1.0 - uv.x); }
vec3 layer(uint l) { return texture(uTerrain, vec3(vUv * uTiling[l], float(l))).rgb; }
float keep(uint a, uint r) { float a8 = texture(uAlpha, vec3(rot(r, vUv), float(a))).r * 255.0; return (a8 + clamp(a8 - 128.0, 0.0, 1.0)) / 256.0; }
void main() {
  if (uSource.a > 0.0) { outColor = uSource; return; }
  vec3 c = vColor;
  if (uTextured) {
    c = layer(vLayers.x);
    for (int i = 0; i < 3; i++) {
      uint l = vLayers[i + 1];
      if (l == 255u) break;
      c = mix(layer(l), c, keep(vAlphas[i], (vRots.x >> (2 * i)) & 3u));
    }
    for (int j = 0; j < 2; j++) {
      uint a = j == 0 ? vAlphas.w : vRots.z;
      if (a == 255u) break;
      c = mix(layer(32u), c, keep(a, (vRots.y >> (2 * j)) & 3u));
    }
  }
  // The vertex normals are the heightfield's, shared by every triangle round a vertex (and across landblocks): no seams.
  vec3 n = normalize(vNormal);
  outColor = vec4(c * (0.55 + 0.45 * max(0.0, dot(n, uLight))), 1.0);
}`;
const FLAT_VS = `#version 300 es
layout(location = 0) in vec2 aPos;
uniform float uDepth;
out vec2 vNdc;
void main() { vNdc = aPos; gl_Position = vec4(aPos, uDepth, 1.0); }`;
const FLAT_FS = `#version 300 es
precision highp float;
uniform vec4 uColor;
out vec4 outColor;
void main() { outColor = uColor; }`;
const SKY_FS = `#version 300 es
precision highp float;
in vec2 vNdc;
uniform vec3 uF, uR, uU; uniform vec2 uHalf; uniform vec4 uSource; uniform vec4 uSkyColor;
out vec4 outColor;
void main() {
  if (uSource.a > 0.0) { outColor = uSource; return; }
  if (uSkyColor.a > 0.0) { outColor = vec4(uSkyColor.rgb, 1.0); return; } // the Region's sky colour at this time of day
  vec3 d = normalize(uF + vNdc.x * uHalf.x * uR + vNdc.y * uHalf.y * uU);
  float t = clamp(d.z * 1.6 + 0.15, 0.0, 1.0);
  outColor = vec4(mix(vec3(0.80, 0.86, 0.92), vec3(0.33, 0.55, 0.86), t), 1.0);
}`;
const LINE_VS = `#version 300 es
layout(location = 0) in vec3 aPos;
uniform mat4 uModel, uViewProj;
void main() { gl_Position = uViewProj * uModel * vec4(aPos, 1.0); }`;

const LIGHT = (() => { const l = [0.35, 0.55, 0.76]; const n = Math.hypot(...l); return l.map(x => x / n); })();
const BODY_COLOR = [0.9, 0.24, 0.78, 1];
// A part whose Surface has not arrived yet is drawn opaque in this neutral grey: a hole for those frames would show
// the sky through a wall, or nothing of a body whose model has arrived (which no longer draws its stand-in).
const PENDING_SURFACE = [0.6, 0.6, 0.6, 1];
// The wireframe's lines, on black (no sky): terrain and models apart.
const WIRE_TERRAIN = [0.45, 1, 0.45, 1], WIRE_MODEL = [0.85, 0.95, 0.85, 1];

/**
 * The "sources" view (opts.sources) draws every pixel in one flat colour telling what drew it, as the software
 * renderer's PixelSource does: what the browser tests read.
 */
export const SOURCE_COLORS = { sky: [0, 0, 1, 1], terrain: [0, 1, 0, 1], exterior: [1, 0, 0, 1], cell: [0.5, 0.5, 0.5, 1], body: [1, 0, 1, 1] };
const NO_SOURCE = [0, 0, 0, 0];

export class Renderer {
  constructor(gl, api) {
    this.gl = gl;
    this.api = api;
    this.world = null;
    this.cache = new Map(); // url → { state: 'loading' | 'ready' | 'failed', value }
    this.meshes = new Map();
    this.materials = new Map();
    this.terrainArrays = null;
    this.drawCalls = 0;
    this.onChange = () => {};
    this.mesh = program(gl, MESH_VS, MESH_FS);
    this.terrain = program(gl, TERRAIN_VS, TERRAIN_FS);
    this.flat = program(gl, FLAT_VS, FLAT_FS);
    this.sky = program(gl, FLAT_VS, SKY_FS);
    this.line = program(gl, LINE_VS, FLAT_FS);
    this.quad = this.buffer2d(new Float32Array([-1, -1, 1, -1, 1, 1, -1, -1, 1, 1, -1, 1]));
    this.dyn2d = gl.createBuffer();
    this.dyn2dVao = gl.createVertexArray();
    gl.bindVertexArray(this.dyn2dVao);
    gl.bindBuffer(gl.ARRAY_BUFFER, this.dyn2d);
    gl.enableVertexAttribArray(0);
    gl.vertexAttribPointer(0, 2, gl.FLOAT, false, 0, 0);
    this.dyn3d = gl.createBuffer();
    this.dyn3dVao = gl.createVertexArray();
    gl.bindVertexArray(this.dyn3dVao);
    gl.bindBuffer(gl.ARRAY_BUFFER, this.dyn3d);
    gl.enableVertexAttribArray(0);
    gl.vertexAttribPointer(0, 3, gl.FLOAT, false, 0, 0);
    gl.bindVertexArray(null);
    this.standIn = this.uploadMesh(prism(8));
  }

  setWorld(world) {
    this.world = world;
    if (world.terrain) this.loadTerrainArrays(world.terrain);
  }

  // ------------------------------------------------------------------ data, fetched once per id

  get(path, kind = 'json') {
    let e = this.cache.get(path);
    if (!e) {
      e = { state: 'loading', value: null };
      this.cache.set(path, e);
      this.api(path, kind).then(v => { e.state = 'ready'; e.value = v; this.onChange(); }, err => { e.state = 'failed'; e.error = err; this.onChange(); });
    }
    return e.state === 'ready' ? e.value : null;
  }

  cell(id) { return this.get(`/api/cell/${hex(id)}`); }
  landblock(lb) { return this.get(`/api/landblock/${hex(lb, 4)}`); }
  model(id) { return this.get(`/api/model/${id}`); }

  material(surfaceId) {
    let m = this.materials.get(surfaceId);
    if (m) return m;
    const s = this.get(`/api/surface/${surfaceId}`);
    if (!s) return null;
    const gl = this.gl;
    // A textured surface is drawn in its texture's mean colour until the texture arrives (never black).
    const c = s.texture && s.average ? s.average : s.color;
    m = { color: [c[0] / 255, c[1] / 255, c[2] / 255, s.blend === 'translucent' ? s.opacity : 1], blend: s.blend, luminous: s.luminous, tex: null };
    this.materials.set(surfaceId, m);
    if (s.texture) {
      this.api(`/api/texture/${surfaceId}`, 'image').then(img => {
        const tex = gl.createTexture();
        gl.bindTexture(gl.TEXTURE_2D, tex);
        gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA, gl.RGBA, gl.UNSIGNED_BYTE, img);
        gl.generateMipmap(gl.TEXTURE_2D);
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.LINEAR_MIPMAP_LINEAR);
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
        m.tex = tex;
        m.color = [1, 1, 1, m.color[3]];
        this.onChange();
      }, () => {});
    }
    return m;
  }

  meshOf(key, json) {
    let m = this.meshes.get(key);
    if (!m) { m = this.uploadMesh(json); this.meshes.set(key, m); }
    return m;
  }

  uploadMesh(json) {
    const gl = this.gl;
    const vao = gl.createVertexArray();
    gl.bindVertexArray(vao);
    const pos = gl.createBuffer();
    gl.bindBuffer(gl.ARRAY_BUFFER, pos);
    gl.bufferData(gl.ARRAY_BUFFER, new Float32Array(json.positions), gl.STATIC_DRAW);
    gl.enableVertexAttribArray(0);
    gl.vertexAttribPointer(0, 3, gl.FLOAT, false, 0, 0);
    const uv = gl.createBuffer();
    gl.bindBuffer(gl.ARRAY_BUFFER, uv);
    gl.bufferData(gl.ARRAY_BUFFER, new Float32Array(json.uvs), gl.STATIC_DRAW);
    gl.enableVertexAttribArray(1);
    gl.vertexAttribPointer(1, 2, gl.FLOAT, false, 0, 0);
    const ib = gl.createBuffer();
    gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, ib);
    gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, new Uint32Array(json.indices), gl.STATIC_DRAW);
    gl.bindVertexArray(null);
    // Edges for the wireframe toggle: each triangle's three sides.
    const edges = new Uint32Array(json.indices.length * 2);
    for (let t = 0; t < json.indices.length; t += 3) {
      const a = json.indices[t], b = json.indices[t + 1], c = json.indices[t + 2];
      edges.set([a, b, b, c, c, a], t * 2);
    }
    const lineVao = gl.createVertexArray();
    gl.bindVertexArray(lineVao);
    gl.bindBuffer(gl.ARRAY_BUFFER, pos);
    gl.enableVertexAttribArray(0);
    gl.vertexAttribPointer(0, 3, gl.FLOAT, false, 0, 0);
    const eb = gl.createBuffer();
    gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, eb);
    gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, edges, gl.STATIC_DRAW);
    gl.bindVertexArray(null);
    return { vao, lineVao, edgeCount: edges.length, parts: json.parts };
  }

  terrainMesh(lb, json) {
    const key = 'terrain' + lb;
    let m = this.meshes.get(key);
    if (m) return m;
    const gl = this.gl;
    const H = (vx, vy) => json.heights[vx * 9 + vy];
    const C = (vx, vy) => json.colors[vx * 9 + vy];
    const N = (vx, vy) => json.normals.slice((vx * 9 + vy) * 3, (vx * 9 + vy) * 3 + 3);
    const pos = [], uv = [], col = [], layers = [], alphas = [], rots = [], normals = [];
    for (let cx = 0; cx < 8; cx++) {
      for (let cy = 0; cy < 8; cy++) {
        const cell = json.cells[cx * 8 + cy];
        const sw = [cx, cy, 0, 1], se = [cx + 1, cy, 1, 1], ne = [cx + 1, cy + 1, 1, 0], nw = [cx, cy + 1, 0, 0];
        const tris = cell.split === 'sw-ne' ? [sw, se, ne, sw, ne, nw] : [sw, se, nw, ne, nw, se];
        const b = cell.blend;
        const ov = b ? b.overlays : [], rd = b ? b.roads : [];
        const L = [b ? b.baseType : 0, ov[0] ? ov[0][0] : 255, ov[1] ? ov[1][0] : 255, ov[2] ? ov[2][0] : 255];
        const A = [ov[0] ? ov[0][1] : 255, ov[1] ? ov[1][1] : 255, ov[2] ? ov[2][1] : 255, rd[0] ? rd[0][1] : 255];
        const R = [(ov[0] ? ov[0][2] : 0) | (ov[1] ? ov[1][2] : 0) << 2 | (ov[2] ? ov[2][2] : 0) << 4,
          (rd[0] ? rd[0][2] : 0) | (rd[1] ? rd[1][2] : 0) << 2, rd[1] ? rd[1][1] : 255, 0];
        for (const [vx, vy, u, v] of tris) {
          pos.push(vx * 24, vy * 24, H(vx, vy));
          normals.push(...N(vx, vy));
          uv.push(u, v);
          const c = C(vx, vy);
          col.push(c[0] / 255, c[1] / 255, c[2] / 255);
          layers.push(...L);
          alphas.push(...A);
          rots.push(...R);
        }
      }
    }
    const vao = gl.createVertexArray();
    gl.bindVertexArray(vao);
    const attr = (loc, data, size, type) => {
      const b = gl.createBuffer();
      gl.bindBuffer(gl.ARRAY_BUFFER, b);
      gl.bufferData(gl.ARRAY_BUFFER, data, gl.STATIC_DRAW);
      gl.enableVertexAttribArray(loc);
      if (type === gl.FLOAT) gl.vertexAttribPointer(loc, size, type, false, 0, 0);
      else gl.vertexAttribIPointer(loc, size, type, 0, 0);
    };
    attr(0, new Float32Array(pos), 3, gl.FLOAT);
    attr(1, new Float32Array(uv), 2, gl.FLOAT);
    attr(2, new Float32Array(col), 3, gl.FLOAT);
    attr(3, new Uint8Array(layers), 4, gl.UNSIGNED_BYTE);
    attr(4, new Uint8Array(alphas), 4, gl.UNSIGNED_BYTE);
    attr(5, new Uint8Array(rots), 4, gl.UNSIGNED_BYTE);
    attr(6, new Float32Array(normals), 3, gl.FLOAT);
    // Every side of every triangle, for the wireframe (LINES over the triangle list itself would skip a third of them).
    const edges = new Uint32Array(pos.length / 3 * 2);
    for (let t = 0; t < pos.length / 3; t += 3) edges.set([t, t + 1, t + 1, t + 2, t + 2, t], t * 2);
    const eb = gl.createBuffer();
    gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, eb);
    gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, edges, gl.STATIC_DRAW);
    gl.bindVertexArray(null);
    m = { vao, count: pos.length / 3, edgeCount: edges.length };
    this.meshes.set(key, m);
    return m;
  }

  /** The Region's terrain textures and alpha maps as two texture arrays (all resized to 256²). */
  async loadTerrainArrays(terrain) {
    const gl = this.gl, size = 256;
    const canvas = new OffscreenCanvas(size, size);
    const ctx = canvas.getContext('2d', { willReadFrequently: true });
    const pixels = async (id) => {
      const img = await this.api(`/api/texture/${id}`, 'image');
      ctx.clearRect(0, 0, size, size);
      ctx.drawImage(img, 0, 0, size, size);
      return ctx.getImageData(0, 0, size, size).data;
    };
    const make = async (ids, mipmapped) => {
      const tex = gl.createTexture();
      gl.bindTexture(gl.TEXTURE_2D_ARRAY, tex);
      gl.texStorage3D(gl.TEXTURE_2D_ARRAY, mipmapped ? Math.log2(size) + 1 : 1, gl.RGBA8, size, size, Math.max(1, ids.length));
      for (let i = 0; i < ids.length; i++) {
        if (!ids[i]) continue;
        try { gl.texSubImage3D(gl.TEXTURE_2D_ARRAY, 0, 0, 0, i, size, size, 1, gl.RGBA, gl.UNSIGNED_BYTE, await pixels(ids[i])); } catch { /* a missing texture stays black */ }
      }
      // Terrain textures repeat many times across a landblock: without mipmaps the distance speckles.
      if (mipmapped) gl.generateMipmap(gl.TEXTURE_2D_ARRAY);
      gl.texParameteri(gl.TEXTURE_2D_ARRAY, gl.TEXTURE_MIN_FILTER, mipmapped ? gl.LINEAR_MIPMAP_LINEAR : gl.LINEAR);
      gl.texParameteri(gl.TEXTURE_2D_ARRAY, gl.TEXTURE_MAG_FILTER, gl.LINEAR);
      return tex;
    };
    const types = terrain.types.map(t => t ? t.texture : null);
    const tiling = new Float32Array(33);
    terrain.types.forEach((t, i) => { tiling[i] = t ? t.tiling : 1; });
    const layersTex = await make(types, true);
    const alphaTex = await make(terrain.alphaMaps, false);
    gl.bindTexture(gl.TEXTURE_2D_ARRAY, alphaTex);
    gl.texParameteri(gl.TEXTURE_2D_ARRAY, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE);
    gl.texParameteri(gl.TEXTURE_2D_ARRAY, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
    this.terrainArrays = { layersTex, alphaTex, tiling };
    this.onChange();
  }

  buffer2d(data) {
    const gl = this.gl;
    const vao = gl.createVertexArray();
    gl.bindVertexArray(vao);
    const b = gl.createBuffer();
    gl.bindBuffer(gl.ARRAY_BUFFER, b);
    gl.bufferData(gl.ARRAY_BUFFER, data, gl.STATIC_DRAW);
    gl.enableVertexAttribArray(0);
    gl.vertexAttribPointer(0, 2, gl.FLOAT, false, 0, 0);
    gl.bindVertexArray(null);
    return { vao, count: data.length / 2 };
  }

  // ------------------------------------------------------------------ one frame

  /** Draws `frame` (a decoded plan); `self` is the session's own body id (not drawn in first person). */
  render(frame, opts, self) {
    const gl = this.gl;
    this.drawCalls = 0;
    const w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
    gl.viewport(0, 0, w, h);
    gl.disable(gl.SCISSOR_TEST);
    gl.depthMask(true);
    gl.colorMask(true, true, true, true);
    gl.stencilMask(0xff);
    gl.clearColor(0, 0, 0, 1);
    gl.clearDepth(1);
    gl.clearStencil(0);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT | gl.STENCIL_BUFFER_BIT);
    if (!frame || !this.world) return;
    const cam = frame.camera;
    const aspect = w / h;
    this.camLb = cam.landblock;
    this.viewProj = multiply(perspective(cam.fov, aspect, 0.05, 2000), viewMatrix(cam.eye, cam.yaw, cam.pitch));
    this.cam = cam;
    this.aspect = aspect;
    this.opts = opts;
    this.self = self;
    gl.enable(gl.DEPTH_TEST);
    gl.depthFunc(gl.LEQUAL);
    gl.enable(gl.STENCIL_TEST);
    let k = 0;
    for (const step of frame.steps) {
      if (step.polygons.length === 0) continue;
      if (++k > 255) { gl.clear(gl.STENCIL_BUFFER_BIT); k = 1; }
      this.stencilRegion(step.polygons, k);
      gl.stencilFunc(gl.EQUAL, k, 0xff);
      gl.stencilOp(gl.KEEP, gl.KEEP, gl.KEEP);
      if (step.kind === STEP_LANDSCAPE) this.drawLandscape(step);
      else if (step.kind === STEP_CLEAR_DEPTH) this.clearDepthInRegion();
      else if (step.kind === STEP_CELL) this.drawCellStep(step);
    }
    gl.disable(gl.STENCIL_TEST);
    this.drawOverlays(frame);
  }

  /** The region's polygons into the stencil as value k (no colour, no depth). */
  stencilRegion(polygons, k) {
    const gl = this.gl;
    const tris = [];
    for (const p of polygons) {
      const n = p.length / 2;
      for (let i = 1; i + 1 < n; i++) tris.push(p[0], p[1], p[2 * i], p[2 * i + 1], p[2 * i + 2], p[2 * i + 3]);
    }
    gl.colorMask(false, false, false, false);
    gl.depthMask(false);
    gl.disable(gl.DEPTH_TEST);
    gl.stencilFunc(gl.ALWAYS, k, 0xff);
    gl.stencilOp(gl.KEEP, gl.KEEP, gl.REPLACE);
    gl.useProgram(this.flat.p);
    gl.uniform1f(this.flat.u.uDepth, 0);
    gl.bindVertexArray(this.dyn2dVao);
    gl.bindBuffer(gl.ARRAY_BUFFER, this.dyn2d);
    gl.bufferData(gl.ARRAY_BUFFER, new Float32Array(tris), gl.STREAM_DRAW);
    gl.drawArrays(gl.TRIANGLES, 0, tris.length / 2);
    this.drawCalls++;
    gl.colorMask(true, true, true, true);
    gl.depthMask(true);
    gl.enable(gl.DEPTH_TEST);
  }

  /** Retail's conditional Z-only clear, inside the current region. */
  clearDepthInRegion() {
    const gl = this.gl;
    gl.colorMask(false, false, false, false);
    gl.depthFunc(gl.ALWAYS);
    gl.useProgram(this.flat.p);
    gl.uniform1f(this.flat.u.uDepth, 1);
    gl.bindVertexArray(this.quad.vao);
    gl.drawArrays(gl.TRIANGLES, 0, this.quad.count);
    this.drawCalls++;
    gl.depthFunc(gl.LEQUAL);
    gl.colorMask(true, true, true, true);
  }

  drawLandscape(step) {
    const gl = this.gl;
    // The sky, behind everything.
    const { f, r, u } = basis(this.cam.yaw, this.cam.pitch);
    const t = Math.tan(this.cam.fov * Math.PI / 360);
    if (this.opts.wireframe) { this.drawLandscapeContents(step); return; }
    gl.depthMask(false);
    gl.useProgram(this.sky.p);
    gl.uniform1f(this.sky.u.uDepth, 1);
    gl.uniform3fv(this.sky.u.uF, f);
    gl.uniform3fv(this.sky.u.uR, r);
    gl.uniform3fv(this.sky.u.uU, u);
    gl.uniform2f(this.sky.u.uHalf, t * this.aspect, t);
    gl.uniform4fv(this.sky.u.uSource, this.source('sky'));
    const sky = this.world.sky ? skyAt(this.world.sky, this.timeOfDay()) : null;
    gl.uniform4fv(this.sky.u.uSkyColor, sky ? [sky.color[0] / 255, sky.color[1] / 255, sky.color[2] / 255, 1] : [0, 0, 0, 0]);
    gl.bindVertexArray(this.quad.vao);
    gl.drawArrays(gl.TRIANGLES, 0, this.quad.count);
    this.drawCalls++;
    if (sky) this.drawSkyObjects(sky.objects);
    gl.depthMask(true);
    this.drawLandscapeContents(step);
  }

  /** The time of day, 0…1: the page's `?time=`, else the Region's day turning with the clock. */
  timeOfDay() {
    const t = this.opts.timeOfDay;
    if (Number.isFinite(t)) return ((t % 1) + 1) % 1;
    const day = this.world.sky && this.world.sky.dayLength;
    return day > 0 ? (Date.now() / 1000 % day) / day : 0.5;
  }

  /**
   * The sky objects (sun, moon, clouds, the dome) round the eye, unlit, behind everything: each turned by its heading
   * about z, then along its arc about y (retail SkyDesc's frame of a sky object, as ACViewer and WorldBuilder read it).
   */
  drawSkyObjects(objects) {
    const gl = this.gl;
    const saved = this.viewProj, kind = this.kind;
    this.viewProj = multiply(perspective(this.cam.fov, this.aspect, 0.1, 1e6), viewMatrix(this.cam.eye, this.cam.yaw, this.cam.pitch));
    this.kind = 'sky';
    this.unlit = true;
    gl.disable(gl.DEPTH_TEST);
    for (const o of objects) {
      const model = this.model(o.gfx);
      if (!model || model.kind !== 'gfx') continue;
      const mesh = this.meshOf('gfx' + o.gfx, model.mesh);
      this.drawMesh(mesh, model.surfaces, skyMatrix(this.cam.eye, o.heading, o.rotation), undefined, true);
    }
    gl.enable(gl.DEPTH_TEST);
    this.unlit = false;
    this.kind = kind;
    this.viewProj = saved;
  }

  drawLandscapeContents(step) {
    // Terrain and building shells of the 3×3 landblocks round the camera (PView.LandscapeRadius).
    const blocks = new Set(this.world.landblocks.map(x => parseInt(x, 16)));
    for (let dx = -1; dx <= 1; dx++) {
      for (let dy = -1; dy <= 1; dy++) {
        const bx = (this.camLb >> 8) + dx, by = (this.camLb & 0xff) + dy;
        if (bx < 0 || by < 0 || bx > 0xfe || by > 0xfe) continue;
        const lb = bx << 8 | by;
        if (!blocks.has(lb)) continue;
        const json = this.landblock(lb);
        if (!json) continue;
        const offset = blockOffset(lb, this.camLb);
        if (!json.flatDungeon) this.drawTerrain(lb, json, offset);
        this.kind = 'exterior';
        for (const b of json.buildings) this.drawModel(b.model, b.frame, b.scale, offset);
      }
    }
    // The land cells' objects: each landblock's outdoor statics (by count, in order), then the bodies.
    for (const run of step.statics) {
      const json = this.landblock(run.landblock);
      if (!json) continue;
      const offset = blockOffset(run.landblock, this.camLb);
      for (let i = 0; i < run.count && i < json.statics.length; i++) this.drawModel(json.statics[i].model, json.statics[i].frame, json.statics[i].scale ?? 1, offset);
    }
    this.drawBodies(step.bodies);
  }

  drawTerrain(lb, json, offset) {
    const gl = this.gl;
    const m = this.terrainMesh(lb, json);
    const p = this.terrain;
    gl.useProgram(p.p);
    gl.uniformMatrix4fv(p.u.uModel, false, modelMatrix([0, 0, 0], [0, 0, 0, 1], 1, offset));
    gl.uniformMatrix4fv(p.u.uViewProj, false, this.viewProj);
    gl.uniform3fv(p.u.uLight, LIGHT);
    gl.uniform4fv(p.u.uSource, this.source('terrain'));
    const ta = this.terrainArrays;
    gl.uniform1i(p.u.uTextured, ta ? 1 : 0);
    if (ta) {
      gl.activeTexture(gl.TEXTURE1);
      gl.bindTexture(gl.TEXTURE_2D_ARRAY, ta.layersTex);
      gl.activeTexture(gl.TEXTURE2);
      gl.bindTexture(gl.TEXTURE_2D_ARRAY, ta.alphaTex);
      gl.activeTexture(gl.TEXTURE0);
      gl.uniform1i(p.u.uTerrain, 1);
      gl.uniform1i(p.u.uAlpha, 2);
      gl.uniform1fv(p.u['uTiling[0]'], ta.tiling);
    } else {
      gl.uniform1i(p.u.uTerrain, 1);
      gl.uniform1i(p.u.uAlpha, 2);
    }
    gl.enable(gl.CULL_FACE);
    gl.bindVertexArray(m.vao);
    if (this.opts.wireframe) {
      gl.useProgram(this.line.p);
      gl.uniformMatrix4fv(this.line.u.uModel, false, modelMatrix([0, 0, 0], [0, 0, 0, 1], 1, offset));
      gl.uniformMatrix4fv(this.line.u.uViewProj, false, this.viewProj);
      gl.uniform4fv(this.line.u.uColor, WIRE_TERRAIN);
      gl.drawElements(gl.LINES, m.edgeCount, gl.UNSIGNED_INT, 0);
    } else gl.drawArrays(gl.TRIANGLES, 0, m.count);
    this.drawCalls++;
    gl.disable(gl.CULL_FACE);
  }

  drawCellStep(step) {
    const cell = this.cell(step.cell);
    if (!cell) return;
    const offset = blockOffset(step.cell >>> 16, this.camLb);
    const mesh = this.meshOf('cell' + step.cell, cell.mesh);
    this.kind = 'cell';
    this.drawMesh(mesh, cell.surfaces, modelMatrix(cell.frame.origin, cell.frame.orientation, 1, offset));
    // The cell's objects in the cell's turn, clipped like the cell (retail DrawObjCellForDummies).
    for (const run of step.statics)
      for (let i = 0; i < run.count && i < cell.statics.length; i++) this.drawModel(cell.statics[i].model, cell.statics[i].frame, cell.statics[i].scale ?? 1, offset);
    this.drawBodies(step.bodies);
  }

  drawBodies(bodies) {
    const kind = this.kind;
    this.kind = 'body';
    for (const b of bodies) {
      if (b.id === this.self) continue; // first person: the eye is inside its own body
      const frame = { origin: b.position, orientation: headingQuat(b.yaw) };
      const offset = blockOffset(b.landblock, this.camLb);
      if (!this.drawModel(this.world.bodySetup, frame, 1, offset, true)) {
        const body = this.world.body;
        const s = [body.radius || 0.5, body.radius || 0.5, body.height || 1.8];
        const m = modelMatrix(b.position.map((x, i) => x + offset[i]), frame.orientation, 1);
        for (let c = 0; c < 3; c++) for (let r = 0; r < 3; r++) m[c * 4 + r] *= s[c];
        this.drawMesh(this.standIn, null, m, BODY_COLOR);
      }
    }
    this.kind = kind;
  }

  source(kind) { return this.opts.sources ? SOURCE_COLORS[kind] : NO_SOURCE; }

  /** A GfxObj or a Setup's parts at `frame` in a landblock shifted by `offset`; false when nothing could be drawn (yet). */
  drawModel(id, frame, scale, offset, mustDraw = false) {
    const model = this.model(id);
    if (!model) return false;
    if (model.kind === 'setup') {
      let drawn = false;
      // A scaled object (scenery) scales its parts' offsets as well as the parts.
      for (const part of model.parts) drawn = this.drawModel(part.gfx, combine(frame, scaledOffset(part.frame, scale)), scale * part.scale, offset) || drawn;
      return drawn || (!mustDraw && model.parts.length > 0);
    }
    const mesh = this.meshOf('gfx' + id, model.mesh);
    this.drawMesh(mesh, model.surfaces, modelMatrix(frame.origin, frame.orientation, scale, offset));
    return true;
  }

  drawMesh(mesh, surfaces, model, solid, twoSided = false) {
    const gl = this.gl;
    const p = this.mesh;
    gl.useProgram(p.p);
    gl.uniformMatrix4fv(p.u.uModel, false, model);
    gl.uniformMatrix4fv(p.u.uViewProj, false, this.viewProj);
    gl.uniform3fv(p.u.uLight, LIGHT);
    gl.uniform1i(p.u.uTex, 0);
    gl.uniform4fv(p.u.uSource, this.source(this.kind));
    if (this.opts.wireframe) {
      gl.useProgram(this.line.p);
      gl.uniformMatrix4fv(this.line.u.uModel, false, model);
      gl.uniformMatrix4fv(this.line.u.uViewProj, false, this.viewProj);
      gl.uniform4fv(this.line.u.uColor, WIRE_MODEL);
      gl.bindVertexArray(mesh.lineVao);
      gl.drawElements(gl.LINES, mesh.edgeCount, gl.UNSIGNED_INT, 0);
      this.drawCalls++;
      return;
    }
    gl.bindVertexArray(mesh.vao);
    for (let pass = 0; pass < 2; pass++) {
      for (const part of mesh.parts) {
        let color = solid || [1, 1, 1, 1], tex = null, blend = 'opaque', lit = true;
        if (!solid && part.surface >= 0 && surfaces) {
          const m = this.material(surfaces[part.surface]);
          if (m) { color = m.color; tex = m.tex; blend = m.blend; lit = !m.luminous && !this.unlit; }
          else color = PENDING_SURFACE;
        }
        if ((blend === 'translucent') !== (pass === 1)) continue;
        gl.uniform4fv(p.u.uColor, color);
        gl.uniform1i(p.u.uHasTex, tex ? 1 : 0);
        gl.uniform1i(p.u.uAlphaTest, blend === 'alphatest' ? 1 : 0);
        gl.uniform1i(p.u.uLit, lit ? 1 : 0);
        if (tex) gl.bindTexture(gl.TEXTURE_2D, tex);
        if (part.twoSided || twoSided) gl.disable(gl.CULL_FACE); else gl.enable(gl.CULL_FACE);
        if (pass === 1) { gl.enable(gl.BLEND); gl.blendFunc(gl.SRC_ALPHA, gl.ONE_MINUS_SRC_ALPHA); gl.depthMask(false); }
        else if (this.kind === 'sky') gl.depthMask(false);
        gl.drawElements(gl.TRIANGLES, part.count * 3, gl.UNSIGNED_INT, part.first * 12);
        this.drawCalls++;
        if (pass === 1 || this.kind === 'sky') { gl.disable(gl.BLEND); gl.depthMask(this.kind !== 'sky'); }
      }
    }
    gl.disable(gl.CULL_FACE);
  }

  // ------------------------------------------------------------------ debug overlays (no stencil, no depth)

  drawOverlays(frame) {
    const gl = this.gl, o = this.opts;
    gl.disable(gl.DEPTH_TEST);
    if (o.regions) {
      const colors = [[1, 0.85, 0.2, 1], [0.2, 1, 1, 1], [1, 0.4, 0.4, 1], [0.6, 1, 0.4, 1], [0.8, 0.6, 1, 1]];
      frame.steps.forEach((s, i) => { if (s.kind !== STEP_CLEAR_DEPTH) for (const p of s.polygons) this.lineLoop2d(p, s.kind === STEP_LANDSCAPE ? [0.2, 0.9, 1, 1] : colors[i % colors.length]); });
    }
    if (o.portals) {
      for (const s of frame.steps) {
        if (s.kind !== STEP_CELL) continue;
        const cell = this.cell(s.cell);
        if (!cell) continue;
        const m = modelMatrix(cell.frame.origin, cell.frame.orientation, 1, blockOffset(s.cell >>> 16, this.camLb));
        for (const p of cell.portals) this.lines3d(loop(p.vertices), m, p.other ? [1, 0.7, 0.1, 1] : [0.2, 0.8, 1, 1]);
      }
    }
    if (o.stabs && (frame.cell & 0xffff) >= 0x100) {
      const root = this.cell(frame.cell);
      if (root) for (const id of root.stabList) {
        const c = this.cell(parseInt(id, 16));
        if (c) this.lines3d(box(c.bounds), modelMatrix([0, 0, 0], [0, 0, 0, 1], 1, blockOffset(parseInt(id, 16) >>> 16, this.camLb)), [0.4, 1, 0.4, 1]);
      }
    }
    if (o.spheres) {
      const bodies = [{ position: frame.position, landblock: frame.cell >>> 16, id: -1 }];
      for (const s of frame.steps) for (const b of s.bodies) if (b.id !== this.self) bodies.push(b);
      for (const b of bodies) {
        const off = blockOffset(b.landblock, this.camLb);
        for (const sp of this.world.body.spheres) {
          const c = [b.position[0] + sp.center[0] + off[0], b.position[1] + sp.center[1] + off[1], b.position[2] + sp.center[2] + off[2]];
          this.lines3d(sphereLines(c, sp.radius), modelMatrix([0, 0, 0], [0, 0, 0, 1]), [1, 0.3, 0.9, 1]);
        }
      }
    }
    gl.enable(gl.DEPTH_TEST);
  }

  lineLoop2d(poly, color) {
    const gl = this.gl;
    gl.useProgram(this.flat.p);
    gl.uniform1f(this.flat.u.uDepth, 0);
    gl.uniform4fv(this.flat.u.uColor, color);
    gl.bindVertexArray(this.dyn2dVao);
    gl.bindBuffer(gl.ARRAY_BUFFER, this.dyn2d);
    gl.bufferData(gl.ARRAY_BUFFER, poly, gl.STREAM_DRAW);
    gl.drawArrays(gl.LINE_LOOP, 0, poly.length / 2);
    this.drawCalls++;
  }

  lines3d(points, model, color) {
    const gl = this.gl;
    gl.useProgram(this.line.p);
    gl.uniformMatrix4fv(this.line.u.uModel, false, model);
    gl.uniformMatrix4fv(this.line.u.uViewProj, false, this.viewProj);
    gl.uniform4fv(this.line.u.uColor, color);
    gl.bindVertexArray(this.dyn3dVao);
    gl.bindBuffer(gl.ARRAY_BUFFER, this.dyn3d);
    gl.bufferData(gl.ARRAY_BUFFER, new Float32Array(points), gl.STREAM_DRAW);
    gl.drawArrays(gl.LINES, 0, points.length / 3);
    this.drawCalls++;
  }
}

/**
 * The sky at time of day `t` (0…1): the colour between the two keyframes round it (the last that began at or before
 * `t`, and the next, wrapping past midnight), and the sky objects shown then — an object is shown all day when its
 * window is empty, else inside its window (which may wrap) — with their arc angle across the window and their
 * GfxObj and heading as the current keyframe replaces them.
 */
export function skyAt(sky, t) {
  const times = sky.times;
  let k = times.length - 1;
  for (let i = 0; i < times.length; i++) if (times[i].begin <= t) k = i;
  const a = times[k], b = times[(k + 1) % times.length];
  let span = b.begin - a.begin, into = t - a.begin;
  if (span <= 0) span += 1;
  if (into < 0) into += 1;
  const f = times.length > 1 ? Math.min(1, into / span) : 0;
  const color = a.fog.map((c, i) => Math.round(c + (b.fog[i] - c) * f));
  const objects = [];
  sky.objects.forEach((o, index) => {
    let progress;
    if (o.beginTime === o.endTime) progress = 0;
    else if (o.beginTime < o.endTime) {
      if (t < o.beginTime || t > o.endTime) return;
      progress = (t - o.beginTime) / (o.endTime - o.beginTime);
    } else {
      if (t < o.beginTime && t > o.endTime) return;
      progress = (t >= o.beginTime ? t - o.beginTime : t + 1 - o.beginTime) / (1 - o.beginTime + o.endTime);
    }
    const replace = a.replaces.find(r => r.index === index);
    const gfx = replace && replace.gfx ? replace.gfx : o.gfx;
    if (!gfx) return;
    objects.push({ gfx, heading: replace ? replace.rotate : 0, rotation: o.beginAngle + (o.endAngle - o.beginAngle) * progress });
  });
  return { color, objects };
}

/** A sky object's matrix: at the eye, turned by `heading` about z, then by `rotation` about y (degrees, negated as retail's frame). */
function skyMatrix(eye, heading, rotation) {
  const h = -heading * Math.PI / 180, r = -rotation * Math.PI / 180;
  const ch = Math.cos(h), sh = Math.sin(h), cr = Math.cos(r), sr = Math.sin(r);
  // Ry(r) · Rz(h), column-major.
  return new Float32Array([
    cr * ch, sh, -sr * ch, 0,
    -cr * sh, ch, sr * sh, 0,
    sr, 0, cr, 0,
    eye[0], eye[1], eye[2], 1,
  ]);
}

function loop(vs) {
  const out = [];
  for (let i = 0; i < vs.length; i++) out.push(...vs[i], ...vs[(i + 1) % vs.length]);
  return out;
}

function box(b) {
  const [x0, y0, z0] = b.min, [x1, y1, z1] = b.max;
  const c = [[x0, y0, z0], [x1, y0, z0], [x1, y1, z0], [x0, y1, z0], [x0, y0, z1], [x1, y0, z1], [x1, y1, z1], [x0, y1, z1]];
  const e = [0, 1, 1, 2, 2, 3, 3, 0, 4, 5, 5, 6, 6, 7, 7, 4, 0, 4, 1, 5, 2, 6, 3, 7];
  return e.flatMap(i => c[i]);
}

function sphereLines(c, r) {
  const out = [], n = 24;
  for (let axis = 0; axis < 3; axis++)
    for (let i = 0; i < n; i++) {
      for (const k of [i, i + 1]) {
        const a = k * 2 * Math.PI / n, p = [0, 0, 0];
        p[axis] = Math.cos(a) * r; p[(axis + 1) % 3] = Math.sin(a) * r;
        out.push(c[0] + p[0], c[1] + p[1], c[2] + p[2]);
      }
    }
  return out;
}

/** A unit prism on its base (the stand-in for a body whose Setup has no parts), as a mesh JSON. */
function prism(sides) {
  const positions = [], uvs = [], indices = [];
  const add = (...ps) => { for (const p of ps) { indices.push(positions.length / 3); positions.push(...p); uvs.push(0, 0); } };
  for (let k = 0; k < sides; k++) {
    const a0 = k * 2 * Math.PI / sides, a1 = (k + 1) * 2 * Math.PI / sides;
    const p0 = [Math.cos(a0), Math.sin(a0), 0], p1 = [Math.cos(a1), Math.sin(a1), 0];
    const u0 = [p0[0], p0[1], 1], u1 = [p1[0], p1[1], 1];
    add(p0, p1, u1); add(p0, u1, u0); add([0, 0, 1], u0, u1); add([0, 0, 0], p1, p0);
  }
  return { positions, uvs, indices, parts: [{ surface: -1, first: 0, count: indices.length / 3, twoSided: false }] };
}

function program(gl, vs, fs) {
  const compile = (type, src) => {
    const s = gl.createShader(type);
    gl.shaderSource(s, src);
    gl.compileShader(s);
    if (!gl.getShaderParameter(s, gl.COMPILE_STATUS)) throw new Error('shader: ' + gl.getShaderInfoLog(s));
    return s;
  };
  const p = gl.createProgram();
  gl.attachShader(p, compile(gl.VERTEX_SHADER, vs));
  gl.attachShader(p, compile(gl.FRAGMENT_SHADER, fs));
  gl.linkProgram(p);
  if (!gl.getProgramParameter(p, gl.LINK_STATUS)) throw new Error('program: ' + gl.getProgramInfoLog(p));
  const u = {};
  const n = gl.getProgramParameter(p, gl.ACTIVE_UNIFORMS);
  for (let i = 0; i < n; i++) { const info = gl.getActiveUniform(p, i); u[info.name] = gl.getUniformLocation(p, info.name); u[info.name.replace('[0]', '')] = u[info.name]; }
  return { p, u };
}

function scaledOffset(frame, scale) {
  return scale === 1 ? frame : { origin: [frame.origin[0] * scale, frame.origin[1] * scale, frame.origin[2] * scale], orientation: frame.orientation };
}
