// The FSM timeline: one row per robot, each bin coloured by the state the
// robot was in, with the slider's cursor and a legend of the states.

import { byId, fitCanvas } from "./format.js";

const FSM_COLOURS = {
  CHOOSE_ANGLE: "#a78bfa", TURNING: "#f59e0b", CHOOSE_STEP: "#c4b5fd", MOVING: "#22c55e",
  DEBOUNCE: "#fde047", FACE_OBSTACLE: "#fb923c", CAMERA_WAIT: "#ef4444", REPEL_TURN: "#3b82f6",
  REPEL_MOVE: "#06b6d4", STOPPED: "#6b7280",
};

export class FsmPanel {
  constructor(canvas, legend, state) {
    this.canvas = canvas;
    this.legend = legend;
    this.state = state;
    this.cache = null;  // the bins drawn once per document and size
    this.cacheKey = "";
  }

  // How many bins the timeline has room for.
  binsWanted() {
    return Math.floor(this.canvas.clientWidth - 80);
  }

  draw(t) {
    const canvas = this.canvas;
    const f = this.state.fsm;
    const ids = f ? Object.keys(f.robots).sort(byId) : [];
    const rowH = Math.max(6, Math.min(18, Math.floor(300 / Math.max(ids.length, 1))));
    canvas.style.height = `${Math.max(60, ids.length * rowH + 24)}px`;
    const dpr = fitCanvas(canvas);
    const ctx = canvas.getContext("2d");
    ctx.clearRect(0, 0, canvas.width, canvas.height);
    if (!f) return;
    const left = 70 * dpr;
    const layout = { left, top: 4 * dpr, width: canvas.width - left - 8 * dpr, h: rowH * dpr, rowH, dpr };
    const span = f.t1_s - f.t0_s;
    const xAt = (tt) => layout.left + ((tt - f.t0_s) / span) * layout.width;
    // The bins only change with new data: drawn once into a cached canvas, the
    // slider then only moves the cursor.
    const key = `${this.state.fsmStamp}:${f.t1_s}:${canvas.width}x${canvas.height}`;
    if (this.cacheKey !== key) {
      this.drawBins(f, ids, layout, xAt);
      this.cacheKey = key;
    }
    ctx.drawImage(this.cache, 0, 0);
    ctx.strokeStyle = "rgba(17,24,39,.7)";
    ctx.lineWidth = 1.5 * dpr;
    // The bins are refetched at most once a second: keep the cursor on them.
    const xc = Math.min(xAt(t), layout.left + layout.width);
    ctx.beginPath();
    ctx.moveTo(xc, layout.top);
    ctx.lineTo(xc, layout.top + ids.length * layout.h);
    ctx.stroke();
    this.drawLegend(f.states);
  }

  drawBins(f, ids, { left, top, width, h, rowH, dpr }, xAt) {
    const canvas = this.canvas;
    this.cache = this.cache || document.createElement("canvas");
    this.cache.width = canvas.width;
    this.cache.height = canvas.height;
    const c = this.cache.getContext("2d");
    c.clearRect(0, 0, this.cache.width, this.cache.height);
    c.font = `${Math.min(11, rowH - 1) * dpr}px system-ui, sans-serif`;
    c.textBaseline = "middle";
    ids.forEach((id, row) => {
      const bins = f.robots[id];
      const y = top + row * h;
      c.fillStyle = "#374151";
      c.fillText(id, 4 * dpr, y + h / 2);
      const w = width / bins.length;
      // One rectangle per run of equal bins.
      for (let k = 0; k < bins.length;) {
        let e = k + 1;
        while (e < bins.length && bins[e] === bins[k]) e++;
        if (bins[k] >= 0) {
          c.fillStyle = FSM_COLOURS[f.states[bins[k]]] || "#9ca3af";
          c.fillRect(left + k * w, y + 1, Math.ceil((e - k) * w), h - 2);
        }
        k = e;
      }
    });
    c.fillStyle = "#6b7280";
    const span = f.t1_s - f.t0_s;
    const yAxis = top + ids.length * h + 10 * dpr;
    for (let k = 0; k <= 5; k++) {
      const tt = f.t0_s + (k * span) / 5;
      c.fillText(`${tt.toFixed(0)} s`, Math.min(xAt(tt), canvas.width - 40 * dpr), yAxis);
    }
  }

  drawLegend(states) {
    const legend = this.legend;
    if (legend.dataset.states === states.join(",")) return;
    legend.dataset.states = states.join(",");
    legend.replaceChildren(...states.map((s) => {
      const key = document.createElement("span");
      key.className = "fsm-key";
      const i = document.createElement("i");
      i.style.background = FSM_COLOURS[s] || "#9ca3af";
      key.append(i, s.toLowerCase().replace(/_/g, " "));
      return key;
    }));
  }
}
