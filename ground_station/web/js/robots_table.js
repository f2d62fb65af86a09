// The robots table: one row per robot (kind, vendor, state, last heard, FSM
// state, scale error, extent ratios, ATE, collisions, memory size).

import { byId, fmt, robotColour } from "./format.js";

// The kind, with "(stand-in since N s)" after a hand-over.
function kindText(r) {
  const handovers = r.handovers || [];
  const since = handovers.length ? ` (stand-in since ${Math.round(handovers[handovers.length - 1].t_s)} s)` : "";
  return (r.kind || "?").toLowerCase() + since;
}

// Scale error of the windowed fit (and of the whole-trial fit), or why there is none.
function scaleText(a) {
  if (a.scale_error === null || a.scale_error === undefined) {
    return a.status === "ok" ? "-" : (a.status || "-").replace(/_/g, " ");
  }
  return fmt(100 * a.scale_error, 1, " %") +
         (a.scale_whole === null || a.scale_whole === undefined ? "" : `, whole ${fmt(100 * (a.scale_whole - 1), 1, " %")}`);
}

export class RobotsTable {
  constructor(table, state) {
    this.body = table.tBodies[0];
    this.state = state;
    this.key = "";  // the robots document last drawn
  }

  draw() {
    const state = this.state;
    // Rebuilt only when the robots document changed.
    const key = `${state.epoch}:${state.robotsStamp}:${state.robots.length}`;
    if (key === this.key) return;
    this.key = key;
    const rows = [...state.robots].sort((a, b) => byId(a.robot_id, b.robot_id)).map((r) => this.row(r));
    this.body.replaceChildren(...rows);
  }

  row(r) {
    const a = r.alignment || {};
    const tr = document.createElement("tr");
    tr.dataset.robot = r.robot_id;
    const cells = [
      r.robot_id, kindText(r), r.dds_vendor || "-", (r.state || "-").toLowerCase(),
      r.age_s === null ? "-" : `${r.age_s.toFixed(1)} s ago`, r.fsm_state || "-",
      scaleText(a),
      `${fmt(a.extent_ratio_x, 2)} / ${fmt(a.extent_ratio_y, 2)}`,
      a.ate_rmse_m === null || a.ate_rmse_m === undefined ? "-" : fmt(1000 * a.ate_rmse_m, 1, " mm"),
      `${r.collisions} (${r.collisions_robot} / ${r.collisions_boundary})`,
      r.memory_size === null ? "-" : String(r.memory_size),
    ];
    cells.forEach((text, i) => {
      const td = document.createElement("td");
      if (i === 0) {
        const sw = document.createElement("span");
        sw.className = "robot-swatch";
        sw.style.background = robotColour(this.state.trial, r.robot_id);
        td.append(sw);
      }
      if (i >= 6) td.className = "num";
      td.append(text);
      if (i === 6 && a.detail) td.title = a.detail;
      tr.append(td);
    });
    return tr;
  }
}
