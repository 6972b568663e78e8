// The page: connects to the server, sends what the player holds down, and draws each frame plan the server sends.
// The server owns the truth (the body, its cell, PView); this page only draws what the plan names.
import { STEP_CELL, STEP_LANDSCAPE, decodeFrame, hex } from './protocol.js';
import { Renderer } from './renderer.js';

const params = new URLSearchParams(location.search);
const token = params.get('token');
const $ = (id) => document.getElementById(id);
const state = { frame: null, frames: 0, self: -1, cellChanges: [], errors: [], connected: false, closed: false, drawCalls: 0, fps: 0 };
window.lintel = state; // read by the browser tests, and handy in the console

function fail(text) {
  const m = $('message');
  m.textContent = text;
  m.hidden = false;
  state.failure = text;
}

function withToken(path) {
  if (!token) return path;
  return path + (path.includes('?') ? '&' : '?') + 'token=' + encodeURIComponent(token);
}

async function api(path, kind = 'json') {
  const r = await fetch(withToken(path));
  if (!r.ok) throw new Error(`${path}: ${r.status} ${await r.text()}`);
  if (kind === 'json') return r.json();
  return createImageBitmap(await r.blob());
}

if (params.get('hud') === '0') { $('hud').style.display = 'none'; $('help').style.display = 'none'; }
const canvas = $('view');
const gl = canvas.getContext('webgl2', { stencil: true, antialias: false, preserveDrawingBuffer: true });
if (!gl) {
  fail('This viewer needs WebGL2, and this browser does not provide it (or it is turned off). Try a current Chrome, Edge or Firefox with hardware acceleration on.');
} else {
  start().catch(e => fail(`The viewer could not start: ${e.message}`));
}

async function start() {
  const renderer = new Renderer(gl, api);
  let world;
  try {
    world = await api('/api/world');
  } catch (e) {
    fail(`Cannot reach the Lintel server (${e.message}). Is \`lintel serve\` running?`);
    return;
  }
  renderer.setWorld(world);
  state.world = world;
  for (const p of world.places) {
    const o = document.createElement('option');
    o.value = p.name;
    o.textContent = p.name;
    $('places').appendChild(o);
  }

  // ---------------------------------------------------------------- input
  const keys = new Set();
  let yaw = parseFloat(params.get('yaw') ?? 'NaN'), pitch = parseFloat(params.get('pitch') ?? '0');
  if (!Number.isFinite(pitch)) pitch = 0;
  const look = { yaw, pitch };
  // Jump as retail: held, it charges (the server shows the charge in the HUD); released, it jumps with the hold this
  // page measured between the key's own event times (as retail's client sends its charge), so a page busy drawing
  // between the two events does not make a tap a charged jump. The key's edges are sent at once, not at the next
  // input tick, so a quick tap is never lost.
  let jumpDownAt = 0;
  addEventListener('keydown', e => {
    if (e.target.tagName === 'SELECT') return;
    const fresh = !keys.has(e.code);
    keys.add(e.code);
    if (e.code === 'Space') { e.preventDefault(); if (fresh) { jumpDownAt = e.timeStamp; sendInput(true); } }
  });
  addEventListener('keyup', e => { const was = keys.delete(e.code); if (e.code === 'Space' && was) sendInput(true, e.timeStamp - jumpDownAt); });
  addEventListener('blur', () => { const jumping = keys.has('Space'); keys.clear(); if (jumping) sendInput(true, performance.now() - jumpDownAt); });
  canvas.addEventListener('click', () => canvas.requestPointerLock?.());
  addEventListener('mousemove', e => {
    if (document.pointerLockElement !== canvas) return;
    look.yaw = wrap(look.yaw + e.movementX * 0.15);
    look.pitch = Math.max(-89, Math.min(89, look.pitch - e.movementY * 0.15));
  });
  $('places').addEventListener('change', e => {
    if (e.target.value) send({ type: 'teleport', place: e.target.value });
    e.target.value = '';
    canvas.focus();
  });
  const toggles = { portals: 't-portals', regions: 't-regions', stabs: 't-stabs', spheres: 't-spheres', wireframe: 't-wire' };
  const opts = { sources: params.get('sources') === '1', timeOfDay: params.has('time') ? parseFloat(params.get('time')) : NaN };
  state.opts = opts;
  state.look = look;
  for (const [k, id] of Object.entries(toggles)) { opts[k] = $(id).checked; $(id).addEventListener('change', e => { opts[k] = e.target.checked; canvas.focus(); }); }

  // ---------------------------------------------------------------- the socket
  const wsUrl = new URL(withToken('/ws' + (params.get('place') ? `?place=${encodeURIComponent(params.get('place'))}` : '')), location.href);
  wsUrl.protocol = wsUrl.protocol === 'https:' ? 'wss:' : 'ws:';
  const ws = new WebSocket(wsUrl);
  ws.binaryType = 'arraybuffer';
  let cellTick = -1;
  const send = (m) => { if (ws.readyState === WebSocket.OPEN) ws.send(JSON.stringify(m)); };
  state.send = send;
  ws.onopen = () => { state.connected = true; sendViewport(); };
  ws.onclose = (e) => {
    state.connected = false;
    state.closed = true;
    state.closeReason = e.reason;
    if (state.failure) return; // the server already said why (a refused place, a fault)
    fail(e.reason
      ? `The Lintel server closed this session: ${e.reason}. Reload this page to start again.`
      : 'The Lintel server went away (the connection closed). Start `lintel serve` again and reload this page.');
  };
  ws.onmessage = (e) => {
    if (typeof e.data === 'string') return onText(JSON.parse(e.data));
    try {
      state.frame = decodeFrame(e.data);
      state.frames++;
      // At once, not at the next animation frame, so a slow page still shows every cell; but never from a frame older
      // than the last cell change (a frame the socket was still sending when the body crossed).
      if (state.frame.tick >= cellTick) showCell(state.frame.cell);
      if (!Number.isFinite(look.yaw)) look.yaw = state.frame.camera.yaw;
    } catch (err) {
      state.errors.push(String(err));
    }
  };
  function onText(m) {
    if (m.type === 'hello') { state.self = m.session; state.hello = m; }
    else if (m.type === 'cell') { cellTick = m.tick; logCell(`${m.from} → ${m.to}`, m); showCell(parseInt(m.to, 16)); } // never dropped, unlike a frame
    else if (m.type === 'teleported') { cellTick = m.tick; logCell(`teleported to ${m.cell}`, m); showCell(parseInt(m.cell, 16)); }
    else if (m.type === 'error') { state.errors.push(m.message); logLine(`error: ${m.message}`); if (m.fatal) fail(`The server refused or ended this session: ${m.message}`); }
  }
  function logCell(text, m) { state.cellChanges.push(m); logLine(text); }
  function logLine(text) {
    const li = document.createElement('li');
    li.textContent = text;
    $('log').prepend(li);
    while ($('log').children.length > 50) $('log').lastChild.remove();
  }
  function sendViewport() { send({ type: 'viewport', aspect: canvas.clientWidth / Math.max(1, canvas.clientHeight), fov: 70 }); }
  addEventListener('resize', sendViewport);

  let lastInput = '', lastSent = 0;
  function sendInput(now, jumpHeldMs) {
    if (!Number.isFinite(look.yaw)) return;
    const fwd = (keys.has('KeyW') ? 1 : 0) - (keys.has('KeyS') ? 1 : 0);
    const strafe = (keys.has('KeyD') ? 1 : 0) - (keys.has('KeyA') ? 1 : 0);
    const m = { type: 'input', forward: fwd, strafe, yaw: round(look.yaw), pitch: round(look.pitch), walk: keys.has('ShiftLeft') || keys.has('ShiftRight'), jump: keys.has('Space') };
    if (jumpHeldMs !== undefined) m.jumpHeld = Math.min(3600, Math.max(0, Math.round(jumpHeldMs) / 1000)); // the server's range
    const text = JSON.stringify(m);
    // Send on every change, and twice a second anyway (a message sent before the socket opened is not lost).
    if ((now || text !== lastInput || performance.now() - lastSent > 500) && ws.readyState === WebSocket.OPEN) {
      send(m);
      lastInput = text;
      lastSent = performance.now();
    }
  }
  state.sendInput = sendInput;
  setInterval(() => {
    const turn = (keys.has('ArrowRight') ? 1 : 0) - (keys.has('ArrowLeft') ? 1 : 0);
    const tilt = (keys.has('ArrowUp') ? 1 : 0) - (keys.has('ArrowDown') ? 1 : 0);
    if (!Number.isFinite(look.yaw)) return;
    look.yaw = wrap(look.yaw + turn * 90 * 0.033);
    look.pitch = Math.max(-89, Math.min(89, look.pitch + tilt * 60 * 0.033));
    sendInput(false);
  }, 33);

  // ---------------------------------------------------------------- drawing and the HUD
  let last = performance.now(), count = 0;
  function loop(now) {
    // The next frame is asked for first: a frame that throws is logged, and drawing goes on.
    requestAnimationFrame(loop);
    try {
      resize();
      renderer.render(state.frame, opts, state.self);
      state.drawCalls = renderer.drawCalls;
      state.terrainTextured = renderer.terrainArrays != null; // the Region's terrain textures are loaded and drawn
      state.rendered = (state.rendered || 0) + (state.frame ? 1 : 0);
      count++;
      if (now - last > 500) { state.fps = Math.round(count * 1000 / (now - last)); count = 0; last = now; }
      hud(renderer);
    } catch (err) {
      if (state.errors.length < 100) state.errors.push(`render: ${err && err.stack || err}`);
    }
  }
  requestAnimationFrame(loop);
}

function resize() {
  const w = canvas.clientWidth, h = canvas.clientHeight;
  if (canvas.width !== w || canvas.height !== h) { canvas.width = w; canvas.height = h; }
}

function hud(renderer) {
  const f = state.frame;
  if (!f) return;
  const env = (f.cell & 0xffff) >= 0x100;
  setText('hud-visible', String(f.steps.filter(s => s.kind === STEP_CELL).length));
  setText('hud-outside', f.landscapeDrawn ? 'yes' : 'no');
  setText('hud-pview', (f.pviewNs / 1000).toFixed(1));
  setText('hud-fps', String(state.fps));
  setText('hud-draws', String(state.drawCalls));
  setText('hud-position', f.position.map(x => x.toFixed(2)).join(', '));
  setText('hud-ground', f.onWalkable ? 'on ground' : 'in the air');
  setText('hud-eye', hex(f.eyeCell));
  const bar = document.getElementById('hud-jump');
  bar.style.width = `${Math.round(f.jumpCharge * 100)}%`;
  bar.parentElement.classList.toggle('charging', f.charging);
  drawMap(renderer, f, env);
}

/** The HUD's cell (the body's), its kind and landblock. */
function showCell(cell) {
  setText('hud-cell', hex(cell));
  setText('hud-kind', (cell & 0xffff) >= 0x100 ? 'EnvCell' : 'LandCell');
  setText('hud-landblock', `landblock ${hex(cell >>> 16, 4)}`);
}

function setText(id, text) {
  const e = document.getElementById(id);
  if (e.textContent !== text) e.textContent = text;
}

/** The root landblock: its EnvCells (or its 8×8 land cells outdoors), the visible cells filled, the body a dot. */
function drawMap(renderer, f, env) {
  const map = document.getElementById('map');
  const ctx = map.getContext('2d');
  ctx.clearRect(0, 0, map.width, map.height);
  const lb = f.cell >>> 16;
  const json = renderer.landblock(lb);
  if (!json) return;
  const visible = new Set(f.steps.filter(s => s.kind === STEP_CELL).map(s => s.cell >>> 0));
  let min = [0, 0], max = [192, 192];
  const cells = json.envCells;
  if (env) { min = [f.position[0] - 30, f.position[1] - 30]; max = [f.position[0] + 30, f.position[1] + 30]; } // a dungeon can be a kilometre long: the 60 m round the body
  const span = Math.max(max[0] - min[0], max[1] - min[1], 1) * 1.05;
  const s = map.width / span;
  const X = (x) => (x - min[0]) * s + 4, Y = (y) => map.height - ((y - min[1]) * s + 4);
  ctx.save();
  ctx.beginPath();
  ctx.rect(0, 0, map.width, map.height);
  ctx.clip();
  if (!env) {
    ctx.strokeStyle = '#345';
    for (let i = 0; i <= 8; i++) { ctx.beginPath(); ctx.moveTo(X(i * 24), Y(0)); ctx.lineTo(X(i * 24), Y(192)); ctx.moveTo(X(0), Y(i * 24)); ctx.lineTo(X(192), Y(i * 24)); ctx.stroke(); }
    ctx.fillStyle = f.landscapeDrawn ? 'rgba(80,160,90,0.25)' : 'transparent';
    ctx.fillRect(X(0), Y(192), 192 * s, 192 * s);
  }
  for (const c of cells) {
    const id = parseInt(c.id, 16) >>> 0;
    const x0 = X(c.bounds.min[0]), y0 = Y(c.bounds.max[1]), w = (c.bounds.max[0] - c.bounds.min[0]) * s, h = (c.bounds.max[1] - c.bounds.min[1]) * s;
    ctx.fillStyle = id === f.cell ? 'rgba(255,210,60,0.8)' : visible.has(id) ? 'rgba(90,200,255,0.6)' : 'rgba(120,120,140,0.25)';
    ctx.fillRect(x0, y0, w, h);
    ctx.strokeStyle = '#789';
    ctx.strokeRect(x0, y0, w, h);
  }
  ctx.fillStyle = '#f4a';
  ctx.beginPath();
  ctx.arc(X(f.position[0]), Y(f.position[1]), 3.5, 0, 2 * Math.PI);
  ctx.fill();
  ctx.restore();
}

function wrap(y) { return ((y % 360) + 360) % 360; }
function round(x) { return Math.round(x * 100) / 100; }
