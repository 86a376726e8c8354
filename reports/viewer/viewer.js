// holowalk replay viewer: decodes a holowalk-replay version 1 file (docs/replay-format.md) in the
// page, draws the robots from their bodies (forward kinematics over the Nao model in the file's
// header) in 3D (three.js) and top-down (canvas), and plays it on a timeline. No network.
// window.holowalk is the page's API for tests and scripts (see the end of this file).
'use strict';
(function () {
  const $ = (id) => document.getElementById(id);
  const api = (window.holowalk = { ready: false, error: null, loadMs: null });
  const startedMs = performance.now();
  const ROLE_NAMES = ['walk', 'goToTarget', 'sprint', 'positioning'];
  const TEAM_COLOURS = { left: 0x3d7bff, right: 0xff4d4d };
  const TEAM_CSS = { left: '#3d7bff', right: '#ff4d4d' };

  // ---- decoding ------------------------------------------------------------------------------

  class ReplayError extends Error {}

  const CRC_TABLE = (() => {
    const t = new Uint32Array(256);
    for (let n = 0; n < 256; n++) {
      let c = n;
      for (let k = 0; k < 8; k++) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
      t[n] = c >>> 0;
    }
    return t;
  })();

  function crc32(bytes) {
    let c = 0xffffffff;
    for (let i = 0; i < bytes.length; i++) c = CRC_TABLE[(c ^ bytes[i]) & 0xff] ^ (c >>> 8);
    return (c ^ 0xffffffff) >>> 0;
  }

  async function inflate(bytes) {
    const stream = new Blob([bytes]).stream().pipeThrough(new DecompressionStream('deflate'));
    return new Uint8Array(await new Response(stream).arrayBuffer());
  }

  async function decodeReplay(bytes, source) {
    const bad = (what) => {
      throw new ReplayError(`replay ${source}: ${what}`);
    };
    const magic = 'HWREPLAY';
    if (bytes.length < 8 || String.fromCharCode(...bytes.subarray(0, 8)) !== magic)
      bad('not a holowalk replay (it does not start with HWREPLAY)');
    const dv = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
    const need = (end, what) => {
      if (bytes.length < end) bad(`truncated: ${bytes.length} bytes, ${what} needs ${end}`);
    };
    need(16, 'the version and header length');
    const version = dv.getUint32(8, true);
    if (version !== 1) bad(`format version ${version}; this page reads version 1`);
    const headerLength = dv.getUint32(12, true);
    const headerAt = 16;
    need(headerAt + headerLength + 8, 'the header');
    const rawLength = dv.getUint32(headerAt + headerLength, true);
    const deflatedLength = dv.getUint32(headerAt + headerLength + 4, true);
    const payloadAt = headerAt + headerLength + 8;
    need(payloadAt + deflatedLength + 4, 'the frames');
    const end = payloadAt + deflatedLength;
    if (bytes.length !== end + 4) bad(`${bytes.length - end - 4} bytes after the checksum`);
    if (crc32(bytes.subarray(0, end)) !== dv.getUint32(end, true))
      bad('checksum mismatch: the file is damaged');
    let header;
    try {
      header = JSON.parse(new TextDecoder().decode(bytes.subarray(headerAt, headerAt + headerLength)));
    } catch (e) {
      bad(`the header is not JSON: ${e.message}`);
    }
    if (header.format !== 'holowalk-replay') bad("the header's format is not holowalk-replay");
    for (const key of ['frame_count', 'columns', 'robots', 'events', 'field', 'model', 'quantisation'])
      if (!(key in header)) bad(`the header has no \`${key}\``);
    let payload;
    try {
      payload = await inflate(bytes.subarray(payloadAt, end));
    } catch (e) {
      bad(`the frame payload does not inflate (${e.message})`);
    }
    if (payload.length !== rawLength)
      bad(`the frame payload inflates to ${payload.length} bytes, not its stated ${rawLength}`);
    const n = header.frame_count;
    const columns = header.columns.length;
    const data = new Int32Array(n * columns);
    let at = 0;
    for (let c = 0; c < columns; c++) {
      let value = 0;
      for (let f = 0; f < n; f++) {
        let z = 0;
        let shift = 0;
        for (;;) {
          if (at >= payload.length || shift > 28) bad(`the frame payload ends inside column ${c} (frame ${f})`);
          const b = payload[at++];
          z |= (b & 0x7f) << shift;
          if (!(b & 0x80)) break;
          shift += 7;
        }
        value = (value + ((z >>> 1) ^ -(z & 1))) | 0;
        data[c * n + f] = value;
      }
    }
    if (at !== payload.length) bad(`${payload.length - at} stray bytes after the last column`);
    return new Replay(header, data, source);
  }

  // ---- the replay ----------------------------------------------------------------------------

  class Replay {
    constructor(header, data, source) {
      this.h = header;
      this.source = source;
      this.n = header.frame_count;
      this.data = data;
      this.q = header.quantisation;
      this.index = {};
      header.columns.forEach((name, i) => (this.index[name] = i));
      this.model = header.model;
      this.jointOfBody = new Array(this.model.bodies.length).fill(-1);
      this.model.joints.forEach((j, k) => (this.jointOfBody[j.child] = k));
    }
    v(name, f) {
      return this.data[this.index[name] * this.n + f];
    }
    time(f) {
      return this.v('time', f) * this.q.time_s;
    }
    gameTime(f) {
      return this.v('game_time', f) * this.q.game_time_s;
    }
    /// The last frame at or before simulated time t (the first frame before it starts).
    frameAt(t) {
      let lo = 0;
      let hi = this.n - 1;
      if (this.n === 0 || t <= this.time(0)) return 0;
      while (lo < hi) {
        const mid = (lo + hi + 1) >> 1;
        if (this.time(mid) <= t + 1e-9) lo = mid;
        else hi = mid - 1;
      }
      return lo;
    }
    ball(f) {
      const s = this.q.position_m;
      return [this.v('ball_x', f) * s, this.v('ball_y', f) * s, this.v('ball_z', f) * s];
    }
    robot(i, f) {
      const p = this.q.position_m;
      const k = this.q.quaternion;
      const col = (name) => this.v(`r${i}.${name}`, f);
      const joints = this.model.joints.map((j) => (col(j.name) * this.q.joint_deg * Math.PI) / 180);
      return {
        torso: [col('x') * p, col('y') * p, col('z') * p],
        quat: [col('qw') * k, col('qx') * k, col('qy') * k, col('qz') * k],
        joints,
        fallen: col('fallen') !== 0,
        set: col('set'),
      };
    }
    /// Field-frame matrices of the 23 bodies (THREE.Matrix4), by forward kinematics.
    bodyMatrices(sample) {
      const [w, x, y, z] = sample.quat;
      const torso = new THREE.Matrix4().compose(
        new THREE.Vector3(...sample.torso),
        new THREE.Quaternion(x, y, z, w).normalize(),
        new THREE.Vector3(1, 1, 1),
      );
      const motion = [];
      const poses = [];
      const t1 = new THREE.Matrix4();
      const rot = new THREE.Matrix4();
      this.model.bodies.forEach((b, i) => {
        const k = this.jointOfBody[i];
        let m;
        if (k < 0) {
          m = torso.clone().multiply(t1.makeTranslation(-b.centre[0], -b.centre[1], -b.centre[2]));
        } else {
          const j = this.model.joints[k];
          const axis = new THREE.Vector3(...j.axis).normalize();
          m = motion[j.parent]
            .clone()
            .multiply(t1.makeTranslation(j.anchor[0], j.anchor[1], j.anchor[2]))
            .multiply(rot.makeRotationAxis(axis, sample.joints[k]))
            .multiply(t1.makeTranslation(-j.anchor[0], -j.anchor[1], -j.anchor[2]));
        }
        motion.push(m);
        poses.push(m.clone().multiply(t1.makeTranslation(b.centre[0], b.centre[1], b.centre[2])));
      });
      return poses;
    }
  }

  // ---- formatting ----------------------------------------------------------------------------

  function clockText(s) {
    const sign = s < 0 ? '-' : '';
    s = Math.abs(s);
    const m = Math.floor(s / 60);
    const r = s - 60 * m;
    return `${sign}${m}:${r < 10 ? '0' : ''}${r.toFixed(1)}`;
  }

  function playerName(side, unum) {
    return `${side === 'left' ? 'L' : 'R'}${unum}`;
  }

  function eventText(e) {
    const who = e.side ? (e.unum ? ` ${playerName(e.side, e.unum)}` : ` ${e.side}`) : '';
    const detail = e.detail ? ` (${e.detail})` : '';
    return `${clockText(e.game_time)} ${e.kind.replace('_', ' ')}${who}${detail}`;
  }

  function roleName(replay, robotIndex, role) {
    if (role < 0) return '–';
    const r = replay.h.robots[robotIndex];
    const team = replay.h.info && replay.h.info.teams && replay.h.info.teams[r.side];
    const set = team && team.sets && team.sets[ROLE_NAMES[role]];
    return set ? `${ROLE_NAMES[role]} (${set})` : ROLE_NAMES[role] || `role ${role}`;
  }

  // ---- 3D scene ------------------------------------------------------------------------------

  const view = {
    renderer: null,
    scene: new THREE.Scene(),
    camera: new THREE.PerspectiveCamera(45, 1.6, 0.05, 200),
    field: null,
    robots: null,
    ball: null,
    orbit: { target: new THREE.Vector3(0, 0, 0), dist: 18, az: -Math.PI / 2, el: 0.75 },
  };
  view.camera.up.set(0, 0, 1);

  function initRenderer() {
    try {
      const r = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
      r.setPixelRatio(window.devicePixelRatio || 1);
      $('view3d').appendChild(r.domElement);
      view.renderer = r;
    } catch (e) {
      $('nowebgl').hidden = false;
    }
    view.scene.background = new THREE.Color(0x0c1014);
    view.scene.add(new THREE.HemisphereLight(0xffffff, 0x334433, 0.9));
    const sun = new THREE.DirectionalLight(0xffffff, 0.6);
    sun.position.set(-5, -8, 12);
    view.scene.add(sun);
    const el = $('view3d');
    let drag = null;
    el.addEventListener('pointerdown', (e) => (drag = { x: e.clientX, y: e.clientY }));
    window.addEventListener('pointerup', () => (drag = null));
    window.addEventListener('pointermove', (e) => {
      if (!drag) return;
      view.orbit.az -= (e.clientX - drag.x) * 0.008;
      view.orbit.el = Math.min(1.55, Math.max(0.05, view.orbit.el + (e.clientY - drag.y) * 0.008));
      drag = { x: e.clientX, y: e.clientY };
      state.dirty = true;
    });
    el.addEventListener('wheel', (e) => {
      e.preventDefault();
      view.orbit.dist = Math.min(80, Math.max(0.8, view.orbit.dist * Math.exp(e.deltaY * 0.001)));
      state.dirty = true;
    });
  }

  function box(w, h, d, colour, x, y, z) {
    const m = new THREE.Mesh(new THREE.BoxGeometry(w, h, d), new THREE.MeshLambertMaterial({ color: colour }));
    m.position.set(x, y, z);
    return m;
  }

  function buildField(f) {
    const g = new THREE.Group();
    const L = f.length_m;
    const W = f.width_m;
    const ground = new THREE.Mesh(new THREE.PlaneGeometry(L + 4, W + 4), new THREE.MeshLambertMaterial({ color: 0x24612b }));
    g.add(ground);
    const lineMat = new THREE.MeshBasicMaterial({ color: 0xffffff });
    const line = (x0, y0, x1, y1) => {
      const len = Math.hypot(x1 - x0, y1 - y0);
      const m = new THREE.Mesh(new THREE.PlaneGeometry(len, 0.05), lineMat);
      m.position.set((x0 + x1) / 2, (y0 + y1) / 2, 0.003);
      m.rotation.z = Math.atan2(y1 - y0, x1 - x0);
      g.add(m);
    };
    for (const [a, b, c, d] of fieldLines(f)) line(a, b, c, d);
    const ring = new THREE.Mesh(
      new THREE.RingGeometry(f.centre_circle_radius_m - 0.025, f.centre_circle_radius_m + 0.025, 64),
      lineMat,
    );
    ring.position.z = 0.003;
    g.add(ring);
    for (const s of [-1, 1]) {
      const x = (s * L) / 2;
      const gw = f.goal_width_m / 2;
      const h = f.goal_height_m;
      const d = f.goal_depth_m;
      const post = 0.05;
      const colour = s < 0 ? 0x8fb4ff : 0xffb0b0;
      for (const y of [-gw, gw]) {
        g.add(box(post, post, h, colour, x + s * post / 2, y, h / 2));
        g.add(box(d, post / 2, post / 2, colour, x + (s * d) / 2, y, h));
      }
      g.add(box(post, 2 * gw, post, colour, x + s * post / 2, 0, h));
      const net = new THREE.Mesh(
        new THREE.PlaneGeometry(h, 2 * gw),
        new THREE.MeshBasicMaterial({ color: 0xdddddd, transparent: true, opacity: 0.25, side: THREE.DoubleSide }),
      );
      net.rotation.y = Math.PI / 2;
      net.position.set(x + s * d, 0, h / 2);
      g.add(net);
    }
    return g;
  }

  function fieldLines(f) {
    const L = f.length_m / 2;
    const W = f.width_m / 2;
    const pd = f.penalty_depth_m;
    const pw = f.penalty_half_width_m;
    const out = [
      [-L, -W, L, -W], [-L, W, L, W], [-L, -W, -L, W], [L, -W, L, W], [0, -W, 0, W],
    ];
    for (const s of [-1, 1]) {
      out.push([s * L, -pw, s * (L - pd), -pw], [s * L, pw, s * (L - pd), pw], [s * (L - pd), -pw, s * (L - pd), pw]);
    }
    return out;
  }

  function bodyGeometry(b) {
    if (b.shape === 'box') return new THREE.BoxGeometry(b.size[0], b.size[1], b.size[2]);
    if (b.shape === 'sphere') return new THREE.SphereGeometry(b.size[0], 16, 10);
    const g = new THREE.CapsuleGeometry(b.size[0], b.size[1], 4, 10);
    g.rotateX(Math.PI / 2); // three's capsule is along y, SimSpark's along z
    return g;
  }

  function buildRobots(replay) {
    const g = new THREE.Group();
    const robots = replay.h.robots.map((r) => {
      const mat = new THREE.MeshLambertMaterial({ color: TEAM_COLOURS[r.side] || 0xcccccc });
      const headMat = new THREE.MeshLambertMaterial({ color: 0xeeeeee });
      const meshes = replay.model.bodies.map((b) => {
        const m = new THREE.Mesh(bodyGeometry(b), b.name === 'head' ? headMat : mat);
        m.matrixAutoUpdate = false;
        g.add(m);
        return m;
      });
      return { meshes };
    });
    return { group: g, robots };
  }

  // ---- top-down view -------------------------------------------------------------------------

  function topTransform(canvas, f) {
    const margin = 0.8;
    const sx = canvas.width / (f.length_m + 2 * margin);
    const sy = canvas.height / (f.width_m + 2 * margin);
    const s = Math.min(sx, sy);
    return {
      s,
      x: (x) => canvas.width / 2 + x * s,
      y: (y) => canvas.height / 2 - y * s,
    };
  }

  function drawTop(replay, frame) {
    const canvas = $('top');
    const ctx = canvas.getContext('2d');
    const f = replay.h.field;
    const t = topTransform(canvas, f);
    ctx.fillStyle = '#1c4d22';
    ctx.fillRect(0, 0, canvas.width, canvas.height);
    ctx.fillStyle = '#24612b';
    ctx.fillRect(t.x(-f.length_m / 2), t.y(f.width_m / 2), f.length_m * t.s, f.width_m * t.s);
    ctx.strokeStyle = '#ffffff';
    ctx.lineWidth = Math.max(1, 0.05 * t.s);
    ctx.beginPath();
    for (const [a, b, c, d] of fieldLines(f)) {
      ctx.moveTo(t.x(a), t.y(b));
      ctx.lineTo(t.x(c), t.y(d));
    }
    ctx.stroke();
    ctx.beginPath();
    ctx.arc(t.x(0), t.y(0), f.centre_circle_radius_m * t.s, 0, 2 * Math.PI);
    ctx.stroke();
    for (const s of [-1, 1]) {
      ctx.fillStyle = s < 0 ? '#8fb4ff' : '#ffb0b0';
      const x0 = s < 0 ? -f.length_m / 2 - f.goal_depth_m : f.length_m / 2;
      ctx.fillRect(t.x(x0), t.y(f.goal_width_m / 2), f.goal_depth_m * t.s, f.goal_width_m * t.s);
    }
    const n = replay.h.robots.length;
    ctx.font = `${Math.max(9, Math.round(0.28 * t.s))}px sans-serif`;
    ctx.textAlign = 'center';
    ctx.textBaseline = 'middle';
    for (let i = 0; i < n; i++) {
      const r = replay.h.robots[i];
      const s = replay.robot(i, frame);
      const [w, qx, qy, qz] = s.quat;
      const q = new THREE.Quaternion(qx, qy, qz, w).normalize();
      const facing = new THREE.Vector3(0, 1, 0).applyQuaternion(q);
      const cx = t.x(s.torso[0]);
      const cy = t.y(s.torso[1]);
      const rad = 0.2 * t.s;
      ctx.beginPath();
      ctx.arc(cx, cy, rad, 0, 2 * Math.PI);
      ctx.fillStyle = s.fallen ? '#333' : TEAM_CSS[r.side];
      ctx.fill();
      ctx.lineWidth = i === state.selected ? 3 : 1;
      ctx.strokeStyle = i === state.selected ? '#ffd479' : s.fallen ? TEAM_CSS[r.side] : '#000';
      ctx.stroke();
      ctx.beginPath();
      ctx.moveTo(cx, cy);
      ctx.lineTo(cx + facing.x * rad * 1.7, cy - facing.y * rad * 1.7);
      ctx.strokeStyle = '#fff';
      ctx.lineWidth = 2;
      ctx.stroke();
      ctx.fillStyle = '#fff';
      ctx.fillText(String(r.unum), cx, cy);
    }
    if (replay.h.field.ball_radius_m > 0) {
      const b = replay.ball(frame);
      ctx.beginPath();
      ctx.arc(t.x(b[0]), t.y(b[1]), Math.max(3, 0.1 * t.s), 0, 2 * Math.PI);
      ctx.fillStyle = '#ff9f1a';
      ctx.fill();
      ctx.strokeStyle = '#000';
      ctx.lineWidth = 1;
      ctx.stroke();
    }
  }

  // ---- state and drawing ---------------------------------------------------------------------

  const state = { replay: null, frame: 0, time: 0, playing: false, speed: 1, selected: -1, dirty: true, drawn: null };

  function drawFrame() {
    const replay = state.replay;
    if (!replay || replay.n === 0) return;
    const f = state.frame;
    const drawn = { frame: f, time: replay.time(f), robots: [], ball: null };
    replay.h.robots.forEach((r, i) => {
      const sample = replay.robot(i, f);
      const poses = replay.bodyMatrices(sample);
      const meshes = view.robots.robots[i].meshes;
      poses.forEach((m, k) => {
        meshes[k].matrix.copy(m);
        meshes[k].matrixWorldNeedsUpdate = true;
      });
      drawn.robots.push({ side: r.side, unum: r.unum, fallen: sample.fallen, parts: meshes.map((m) => [m.matrix.elements[12], m.matrix.elements[13], m.matrix.elements[14]]) });
    });
    const b = replay.ball(f);
    view.ball.position.set(b[0], b[1], b[2]);
    view.ball.visible = replay.h.field.ball_radius_m > 0;
    drawn.ball = [view.ball.position.x, view.ball.position.y, view.ball.position.z];
    state.drawn = drawn;
    // camera
    const o = view.orbit;
    const mode = $('camera').value;
    if (mode === 'ball') o.target.set(b[0], b[1], 0.1);
    else if (mode.startsWith('robot')) {
      const i = Number(mode.slice(5));
      const p = drawn.robots[i].parts[0];
      o.target.set(p[0], p[1], 0.3);
    }
    view.camera.position.set(
      o.target.x + o.dist * Math.cos(o.el) * Math.cos(o.az),
      o.target.y + o.dist * Math.cos(o.el) * Math.sin(o.az),
      o.target.z + o.dist * Math.sin(o.el),
    );
    view.camera.lookAt(o.target);
    if (view.renderer) {
      const el = $('view3d');
      const w = el.clientWidth || 640;
      const h = el.clientHeight || 400;
      if (view.renderer.domElement.width !== Math.round(w * view.renderer.getPixelRatio())) view.renderer.setSize(w, h, false);
      view.renderer.domElement.style.width = '100%';
      view.renderer.domElement.style.height = '100%';
      view.camera.aspect = w / h;
      view.camera.updateProjectionMatrix();
      view.renderer.render(view.scene, view.camera);
    }
    drawTop(replay, f);
    // header, timeline, players
    $('clock').textContent = clockText(replay.gameTime(f));
    const mode2 = replay.v('play_mode', f);
    $('mode').textContent = (replay.h.play_modes || [])[mode2] || `play mode ${mode2}`;
    $('score').textContent = `${teamLabel(replay, 'left')} ${replay.v('score_left', f)} : ${replay.v('score_right', f)} ${teamLabel(replay, 'right')}`;
    $('scrub').value = String(f);
    $('time').textContent = `t ${replay.time(f).toFixed(2)} s · frame ${f + 1}/${replay.n}`;
    updatePlayers(replay, f);
  }

  function teamLabel(replay, side) {
    const team = replay.h.info.teams && replay.h.info.teams[side];
    if (team && team.agent) return team.agent;
    const r = replay.h.robots.find((x) => x.side === side);
    return r ? r.team : side;
  }

  function updatePlayers(replay, f) {
    const rows = $('players').tBodies[0].rows;
    replay.h.robots.forEach((r, i) => {
      const s = replay.robot(i, f);
      const row = rows[i];
      row.className = `${r.side}${s.fallen ? ' fallen' : ''}${i === state.selected ? ' selected' : ''}`;
      row.cells[3].textContent = roleName(replay, i, s.set);
      row.cells[4].textContent = s.fallen ? 'fallen' : 'upright';
      row.cells[5].textContent = `${s.torso[0].toFixed(2)}, ${s.torso[1].toFixed(2)}`;
    });
  }

  function seekFrame(f) {
    const replay = state.replay;
    state.frame = Math.max(0, Math.min(replay.n - 1, f | 0));
    state.time = replay.time(state.frame);
    drawFrame();
  }

  function seekTime(t) {
    const replay = state.replay;
    state.time = Math.max(replay.time(0), Math.min(replay.time(replay.n - 1), t));
    state.frame = replay.frameAt(state.time);
    drawFrame();
  }

  function setPlaying(on) {
    state.playing = on && !!state.replay && state.replay.n > 1;
    $('play').innerHTML = state.playing ? '&#10074;&#10074;' : '&#9654;';
  }

  let lastTick = null;
  function tick(now) {
    if (state.playing && state.replay) {
      const dt = lastTick === null ? 0 : (now - lastTick) / 1000;
      const end = state.replay.time(state.replay.n - 1);
      state.time = Math.min(end, state.time + dt * state.speed);
      const f = state.replay.frameAt(state.time);
      if (f !== state.frame || state.dirty) {
        state.frame = f;
        drawFrame();
        state.dirty = false;
      }
      if (state.time >= end) setPlaying(false);
    } else if (state.dirty && state.replay) {
      drawFrame();
      state.dirty = false;
    }
    lastTick = now;
    requestAnimationFrame(tick);
  }

  // ---- loading -------------------------------------------------------------------------------

  function showError(message) {
    api.error = message;
    $('error').textContent = message;
    $('error').hidden = false;
  }

  function markerButtons(replay) {
    const box = $('markers');
    box.innerHTML = '';
    const t0 = replay.n ? replay.time(0) : 0;
    const t1 = replay.n ? replay.time(replay.n - 1) : 1;
    const span = Math.max(1e-9, t1 - t0);
    for (const e of replay.h.events) {
      if (e.kind !== 'goal' && e.kind !== 'fall') continue;
      const b = document.createElement('button');
      b.type = 'button';
      b.className = e.kind;
      b.innerHTML = e.kind === 'goal' ? '&#9679;' : '&#9650;';
      b.title = eventText(e);
      b.dataset.time = String(e.t);
      b.style.left = `${(100 * (e.t - t0)) / span}%`;
      b.addEventListener('click', () => seekTime(e.t));
      box.appendChild(b);
    }
    // goals on top of falls
    for (const b of Array.from(box.querySelectorAll('button.goal'))) box.appendChild(b);
  }

  function eventList(replay) {
    const list = $('events');
    list.innerHTML = '';
    const shown = replay.h.events.filter((e) => e.kind !== 'referee_move').slice(0, 3000);
    for (const e of shown) {
      const li = document.createElement('li');
      li.textContent = eventText(e);
      li.className = e.kind;
      li.addEventListener('click', () => seekTime(e.t));
      list.appendChild(li);
    }
    const moves = replay.h.events.length - replay.h.events.filter((e) => e.kind !== 'referee_move').length;
    if (moves) {
      const li = document.createElement('li');
      li.textContent = `(${moves} referee moves of players, not listed)`;
      list.appendChild(li);
    }
  }

  function playerTable(replay) {
    const body = $('players').tBodies[0];
    body.innerHTML = '';
    const camera = $('camera');
    camera.innerHTML = '<option value="orbit">orbit (drag, wheel)</option>';
    if (replay.h.field.ball_radius_m > 0) camera.innerHTML += '<option value="ball">follow the ball</option>';
    replay.h.robots.forEach((r, i) => {
      const row = body.insertRow();
      for (const text of [`${r.side} ${r.team}`, String(r.unum), r.agent || '–', '', '', '']) row.insertCell().textContent = text;
      row.addEventListener('click', () => select(i));
      const o = document.createElement('option');
      o.value = `robot${i}`;
      o.textContent = `follow ${playerName(r.side, r.unum)} (${r.agent || r.team})`;
      camera.appendChild(o);
    });
  }

  function select(i) {
    state.selected = i;
    if (i >= 0) $('camera').value = `robot${i}`;
    state.dirty = true;
  }

  function load(replay) {
    state.replay = replay;
    if (view.robots) view.scene.remove(view.robots.group);
    if (view.field) view.scene.remove(view.field);
    if (view.ball) view.scene.remove(view.ball);
    view.field = buildField(replay.h.field);
    view.scene.add(view.field);
    view.robots = buildRobots(replay);
    view.scene.add(view.robots.group);
    view.ball = new THREE.Mesh(
      new THREE.SphereGeometry(Math.max(0.01, replay.h.field.ball_radius_m), 20, 14),
      new THREE.MeshLambertMaterial({ color: 0xff9f1a }),
    );
    view.scene.add(view.ball);
    $('title').textContent = `${replay.source}: ${replay.h.title || replay.h.kind}`;
    document.title = `holowalk replay: ${replay.h.title || replay.source}`;
    $('scrub').max = String(Math.max(0, replay.n - 1));
    $('info').textContent = JSON.stringify({ kind: replay.h.kind, hz: replay.h.hz, frames: replay.n, ...replay.h.info }, null, 1);
    playerTable(replay);
    markerButtons(replay);
    eventList(replay);
    state.selected = -1;
    setPlaying(false);
    if (replay.n === 0) {
      showError(`replay ${replay.source}: it has no frames`);
      return;
    }
    seekFrame(0);
  }

  async function loadBytes(bytes, source) {
    try {
      const replay = await decodeReplay(bytes, source);
      api.error = null;
      $('error').hidden = true;
      load(replay);
      return true;
    } catch (e) {
      showError(e instanceof ReplayError ? e.message : `replay ${source}: ${e.message}`);
      return false;
    }
  }

  function base64Bytes(text) {
    const s = atob(text.replace(/\s+/g, ''));
    const out = new Uint8Array(s.length);
    for (let i = 0; i < s.length; i++) out[i] = s.charCodeAt(i);
    return out;
  }

  function wire() {
    $('play').addEventListener('click', () => {
      if (state.replay && state.frame >= state.replay.n - 1) seekFrame(0);
      setPlaying(!state.playing);
    });
    $('speed').addEventListener('change', (e) => (state.speed = Number(e.target.value)));
    $('scrub').addEventListener('input', (e) => seekFrame(Number(e.target.value)));
    $('camera').addEventListener('change', () => (state.dirty = true));
    window.addEventListener('keydown', (e) => {
      if (e.code === 'Space' && e.target.tagName !== 'INPUT' && e.target.tagName !== 'SELECT') {
        e.preventDefault();
        $('play').click();
      }
    });
    window.addEventListener('resize', () => (state.dirty = true));
    $('top').addEventListener('click', (e) => {
      const replay = state.replay;
      if (!replay) return;
      const c = $('top');
      const rect = c.getBoundingClientRect();
      const px = ((e.clientX - rect.left) * c.width) / rect.width;
      const py = ((e.clientY - rect.top) * c.height) / rect.height;
      const t = topTransform(c, replay.h.field);
      let best = -1;
      let bestD = 0.5;
      replay.h.robots.forEach((r, i) => {
        const s = replay.robot(i, state.frame);
        const d = Math.hypot(t.x(s.torso[0]) - px, t.y(s.torso[1]) - py) / t.s;
        if (d < bestD) [best, bestD] = [i, d];
      });
      select(best);
    });
    $('file').addEventListener('change', async (e) => {
      const file = e.target.files[0];
      if (file) await loadBytes(new Uint8Array(await file.arrayBuffer()), file.name);
    });
    document.addEventListener('dragover', (e) => e.preventDefault());
    document.addEventListener('drop', async (e) => {
      e.preventDefault();
      const file = e.dataTransfer.files[0];
      if (file) await loadBytes(new Uint8Array(await file.arrayBuffer()), file.name);
    });
  }

  // ---- the page's API ------------------------------------------------------------------------
  Object.assign(api, {
    /// What is drawn now: frame, simulated and game time, the clock text, the ball, and per robot
    /// the field-frame positions of its 23 body meshes.
    state: () => ({ ...state.drawn, gameTime: state.replay ? state.replay.gameTime(state.frame) : 0, clock: $('clock').textContent }),
    frameCount: () => (state.replay ? state.replay.n : 0),
    times: () => (state.replay ? Array.from({ length: state.replay.n }, (_, f) => state.replay.time(f)) : []),
    events: () => (state.replay ? state.replay.h.events : []),
    seekTime,
    seekFrame,
    play: (speed) => {
      if (speed) state.speed = speed;
      setPlaying(true);
    },
    pause: () => setPlaying(false),
    loadBytes,
    webgl: () => !!view.renderer,
  });

  async function main() {
    wire();
    initRenderer();
    const el = $('replay-data');
    await loadBytes(base64Bytes(el.textContent), el.dataset.source || 'replay');
    api.loadMs = performance.now() - startedMs;
    api.ready = true;
    requestAnimationFrame(tick);
  }
  main();
})();
