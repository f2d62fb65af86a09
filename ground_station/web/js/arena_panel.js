// The arena canvas: the coverage map coloured by first-covered time, truth
// paths and bodies, the aligned dead-reckoning ghosts and the hand-over
// rings, all at trial time t. Mocap frame, y up on screen.

import { lastAtOrBefore, fitCanvas, robotColour } from "./format.js";

const MAGMA = [[59, 15, 112], [140, 41, 129], [222, 73, 104], [254, 159, 109], [252, 253, 191]];

// 256-entry colour table of the "when covered" ramp (early dark, late light).
const MAGMA_LUT = (() => {
  const lut = new Uint8Array(256 * 3);
  for (let n = 0; n < 256; n++) {
    const x = (n / 255) * (MAGMA.length - 1);
    const i = Math.min(Math.floor(x), MAGMA.length - 2), u = x - i;
    for (let k = 0; k < 3; k++) lut[3 * n + k] = Math.round(MAGMA[i][k] + u * (MAGMA[i + 1][k] - MAGMA[i][k]));
  }
  return lut;
})();

function arenaTransform(arena, canvas) {
  const a = arena;
  const w = canvas.width, h = canvas.height, pad = 16;
  const sx = (w - 2 * pad) / Math.max(a.x_max_m - a.x_min_m, 1e-6);
  const sy = (h - 2 * pad) / Math.max(a.y_max_m - a.y_min_m, 1e-6);
  const s = Math.min(sx, sy);
  const ox = (w - s * (a.x_max_m - a.x_min_m)) / 2, oy = (h - s * (a.y_max_m - a.y_min_m)) / 2;
  // Mocap frame: y up on screen.
  return { s, X: (x) => ox + (x - a.x_min_m) * s, Y: (y) => h - oy - (y - a.y_min_m) * s };
}

export class ArenaPanel {
  constructor(canvas, state) {
    this.canvas = canvas;
    this.state = state;
    this.mapCanvas = null;  // the coverage map at the last drawn time, one pixel a block
    this.mapKey = "";
  }

  draw(t) {
    const state = this.state;
    const canvas = this.canvas;
    const dpr = fitCanvas(canvas);
    const ctx = canvas.getContext("2d");
    ctx.clearRect(0, 0, canvas.width, canvas.height);
    if (!state.trial || !state.trial.arena || state.trial.arena.outer.length < 3) return;
    const T = arenaTransform(state.trial.arena, canvas);
    this.drawMapAndWalls(ctx, T, dpr, t);
    let drawn = 0;
    // Many robots: thinner, lighter paths and no labels, so the map stays readable.
    const crowded = Object.keys(state.tracks).length > 12;
    for (const [id, tr] of Object.entries(state.tracks)) {
      const colour = robotColour(state.trial, id);
      drawn += this.drawGhost(ctx, T, dpr, t, id, tr, colour);
      const n = lastAtOrBefore(tr.truth, t);
      if (n < 0) continue;
      ctx.lineWidth = (crowded ? 0.8 : 1.6) * dpr;
      ctx.strokeStyle = colour;
      ctx.globalAlpha = crowded ? 0.6 : 1;
      ctx.beginPath();
      for (let i = 0; i <= n; i++) {
        const x = T.X(tr.truth[3 * i + 1]), y = T.Y(tr.truth[3 * i + 2]);
        i ? ctx.lineTo(x, y) : ctx.moveTo(x, y);
      }
      ctx.stroke();
      ctx.globalAlpha = 1;
      drawn += n + 1;
      this.drawBody(ctx, T, dpr, t, id, tr, n, colour, crowded);
    }
    this.drawHandovers(ctx, T, dpr, t);
    state.arenaPointsDrawn = drawn;
  }

  drawMapAndWalls(ctx, T, dpr, t) {
    const a = this.state.trial.arena;
    const polygon = (pts) => {
      ctx.beginPath();
      pts.forEach(([x, y], i) => (i ? ctx.lineTo(T.X(x), T.Y(y)) : ctx.moveTo(T.X(x), T.Y(y))));
      ctx.closePath();
    };
    const img = this.coverageImage(t);
    if (img) {
      const m = this.state.map;
      ctx.imageSmoothingEnabled = false;
      ctx.drawImage(img, T.X(m.x0_m), T.Y(m.y0_m + m.rows * m.cell_m), m.cols * m.cell_m * T.s, m.rows * m.cell_m * T.s);
    }
    ctx.lineWidth = 2 * dpr;
    ctx.strokeStyle = "#111827";
    polygon(a.outer);
    ctx.stroke();
    for (const hole of a.holes) {
      polygon(hole);
      ctx.fillStyle = "#9ca3af";
      ctx.fill();
      ctx.stroke();
    }
  }

  // The coverage map at time t as an image, one pixel a block (cached per time step).
  coverageImage(t) {
    const m = this.state.map;
    if (!m || !m.values) return null;
    const limit = Math.floor(t / m.t_unit_s) + 1;  // cells covered by t have 1 <= value <= limit
    const key = `${this.state.mapStamp}:${limit}:${m.cols}x${m.rows}`;
    if (this.mapKey === key) return this.mapCanvas;
    this.mapCanvas = this.mapCanvas || document.createElement("canvas");
    this.mapCanvas.width = m.cols;
    this.mapCanvas.height = m.rows;
    const ctx = this.mapCanvas.getContext("2d");
    const img = ctx.createImageData(m.cols, m.rows);
    const px = img.data;
    const scale = 255 / Math.max(limit - 1, 1);
    for (let j = 0; j < m.rows; j++) {
      const row = m.rows - 1 - j;  // image rows go down, y goes up
      for (let i = 0; i < m.cols; i++) {
        const v = m.values[j * m.cols + i];
        if (v === 0xffff) continue;  // outside the arena: transparent
        const k = 4 * (row * m.cols + i);
        if (v === 0xfffe) {  // wall-clearance band: not part of the coverable area
          px[k] = 240; px[k + 1] = 225; px[k + 2] = 200; px[k + 3] = 255;
        } else if (v === 0 || v > limit) {
          px[k] = 229; px[k + 1] = 231; px[k + 2] = 235; px[k + 3] = 255;
        } else {
          const c = 3 * Math.min(255, Math.round((v - 1) * scale));
          px[k] = MAGMA_LUT[c]; px[k + 1] = MAGMA_LUT[c + 1]; px[k + 2] = MAGMA_LUT[c + 2]; px[k + 3] = 210;
        }
      }
    }
    ctx.putImageData(img, 0, 0);
    this.mapKey = key;
    return this.mapCanvas;
  }

  // Odometry (robot's odom frame) -> arena, by the fit the ghost selector names; null: no ghost.
  ghostTransform(robotId) {
    const state = this.state;
    if (state.ghost === "off") return null;
    const r = state.robots.find((x) => x.robot_id === robotId);
    const fit = r && r.alignment && r.alignment[state.ghost];
    if (!fit) return null;
    // The fit maps truth to odometry, o = s R p + t; the ghost is p = R^T (o - t) / s.
    const c = Math.cos(fit.rotation_rad), s = Math.sin(fit.rotation_rad);
    const k = state.ghost === "sim2" ? 1 / fit.scale : 1;
    return (ox, oy) => {
      const dx = ox - fit.tx_m, dy = oy - fit.ty_m;
      return [k * (c * dx + s * dy), k * (-s * dx + c * dy)];
    };
  }

  // Ghost: the robot's own belief, mapped into the arena by the fit. Returns the points drawn.
  drawGhost(ctx, T, dpr, t, id, tr, colour) {
    const g = this.ghostTransform(id);
    const nOdom = lastAtOrBefore(tr.odom, t);
    if (!g || nOdom <= 0) return 0;
    ctx.setLineDash([5 * dpr, 4 * dpr]);
    ctx.lineWidth = 1.2 * dpr;
    ctx.strokeStyle = colour;
    ctx.globalAlpha = 0.55;
    ctx.beginPath();
    for (let i = 0; i <= nOdom; i++) {
      const [x, y] = g(tr.odom[3 * i + 1], tr.odom[3 * i + 2]);
      i ? ctx.lineTo(T.X(x), T.Y(y)) : ctx.moveTo(T.X(x), T.Y(y));
    }
    ctx.stroke();
    ctx.setLineDash([]);
    ctx.globalAlpha = 1;
    return nOdom + 1;
  }

  // The body at time t (the newest raw pose when following the end), its heading and label.
  drawBody(ctx, T, dpr, t, id, tr, n, colour, crowded) {
    const state = this.state;
    let px = tr.truth[3 * n + 1], py = tr.truth[3 * n + 2], yaw = null;
    if (tr.head && tr.head[0] <= t + 1e-6 && (state.sliderT === null || tr.head[0] >= tr.truth[3 * n])) {
      [, px, py, yaw] = tr.head;
    }
    const radius = state.trial.robot_radius_m;
    const r = Math.max(radius * T.s, 3 * dpr);
    ctx.beginPath();
    ctx.arc(T.X(px), T.Y(py), r, 0, 2 * Math.PI);
    ctx.fillStyle = colour;
    ctx.fill();
    ctx.strokeStyle = "#fff";
    ctx.lineWidth = 1.5 * dpr;
    ctx.stroke();
    if (yaw !== null) {
      ctx.beginPath();
      ctx.moveTo(T.X(px), T.Y(py));
      ctx.lineTo(T.X(px + 1.6 * radius * Math.cos(yaw)), T.Y(py + 1.6 * radius * Math.sin(yaw)));
      ctx.stroke();
    }
    if (!crowded) {
      ctx.fillStyle = "#111827";
      ctx.font = `${11 * dpr}px system-ui, sans-serif`;
      ctx.fillText(id, T.X(px) + r + 2 * dpr, T.Y(py) - r);
    }
  }

  // Where a robot's track changes hands (a sim stand-in took over): a ring and
  // "REAL->SIM 12 s" at the stand-in's first pose, once the slider reaches it.
  drawHandovers(ctx, T, dpr, t) {
    const state = this.state;
    for (const r of state.robots) {
      for (const h of r.handovers || []) {
        if (h.t_s > t || h.x_m === null || !Number.isFinite(h.x_m)) continue;
        ctx.beginPath();
        ctx.arc(T.X(h.x_m), T.Y(h.y_m), 2.2 * state.trial.robot_radius_m * T.s, 0, 2 * Math.PI);
        ctx.setLineDash([3 * dpr, 3 * dpr]);
        ctx.strokeStyle = "#111827";
        ctx.lineWidth = 1.5 * dpr;
        ctx.stroke();
        ctx.setLineDash([]);
        ctx.fillStyle = "#111827";
        ctx.font = `${10 * dpr}px system-ui, sans-serif`;
        ctx.fillText(`${r.robot_id} ${h.from}->${h.to} ${Math.round(h.t_s)} s`, T.X(h.x_m) + 8 * dpr, T.Y(h.y_m) + 14 * dpr);
      }
    }
  }
}
