// Fetches the dashboard server's JSON documents into the page state, each
// only what is newer than what the state holds (README.md "Endpoints").

import { clearData } from "./state.js";

async function getJson(path) {
  const res = await fetch(path, { cache: "no-store" });
  const body = await res.json().catch(() => ({ error: `bad JSON from ${path}` }));
  if (!res.ok) throw new Error(body.error || `${path}: HTTP ${res.status}`);
  return body;
}

export class Loader {
  // `fsmBins()`: how many FSM bins the timeline has room for; `onClear()`:
  // called when a new epoch drops what was fetched.
  constructor(state, { fsmBins, onClear, setTrialId }) {
    Object.assign(this, { state, fsmBins, onClear, setTrialId });
    this.lastMapFetch = 0;  // performance.now() of the last whole-document fetches
    this.lastFsmFetch = 0;
  }

  async loadTrial() {
    const state = this.state;
    const trial = await getJson("/api/trial");
    if (trial.epoch !== state.epoch) {
      clearData(state);
      this.onClear();
    }
    state.trial = trial;
    state.epoch = trial.epoch;
    state.live = trial.live;
    state.tEnd = Math.max(state.tEnd, trial.t_end_s);
    this.setTrialId(trial.trial_id || trial.log_path);
    if (trial.arena && trial.arena.error) state.error = trial.arena.error;
  }

  async fetchCoverage() {
    const cov = this.state.coverage;
    const doc = await getJson(`/api/coverage?after=${cov.stamp}`);
    cov.t.push(...doc.t_s);
    cov.c.push(...doc.c);
    Object.assign(cov, { stamp: doc.stamp, t95: doc.t95_s, target: doc.target, now: doc.coverage_now });
    cov.total = doc.total_points;
  }

  async fetchTracks() {
    const state = this.state;
    const doc = await getJson(`/api/tracks?after=${state.tracksStamp}`);
    for (const [id, r] of Object.entries(doc.robots)) {
      const t = state.tracks[id] || (state.tracks[id] = { truth: [], odom: [], head: null });
      // Flat arrays: concat keeps them flat without per-element spread limits.
      t.truth = t.truth.concat(r.truth);
      t.odom = t.odom.concat(r.odom);
      t.head = r.truth_head;
      t.truthRaw = r.truth_raw;
      t.odomRaw = r.odom_raw;
    }
    state.tracksStamp = doc.stamp;
  }

  async fetchRobots() {
    const doc = await getJson("/api/robots");
    this.state.robots = doc.robots;
    this.state.robotsStamp = doc.stamp;
  }

  async fetchEvents() {
    const state = this.state;
    const doc = await getJson(`/api/events?after=${state.eventsLastId}&limit=500`);
    const fresh = doc.events;
    state.events = state.events.concat(fresh).slice(-2000);
    state.eventsLastId = Math.max(state.eventsLastId, doc.last_id);
    state.eventsTotal = doc.total;
    state.freshEvents = fresh.map((e) => e.id);
  }

  async fetchMap() {
    const doc = await getJson("/api/coverage_map");
    if (doc.cols > 0) {
      const bin = atob(doc.cells);
      const cells = new Uint16Array(doc.cols * doc.rows);
      for (let i = 0; i < cells.length; i++) cells[i] = bin.charCodeAt(2 * i) | (bin.charCodeAt(2 * i + 1) << 8);
      doc.values = cells;
    }
    this.state.map = doc;
    this.state.mapStamp = doc.stamp;
    this.lastMapFetch = performance.now();
  }

  async fetchFsm() {
    const state = this.state;
    const bins = Math.max(50, Math.min(1500, this.fsmBins()));
    const t1 = Math.max(state.tEnd, 1);
    state.fsm = await getJson(`/api/fsm?bins=${bins}&t0_s=0&t1_s=${t1.toFixed(3)}`);
    state.fsmStamp = state.fsm.stamp;
    this.lastFsmFetch = performance.now();
  }

  async loadAll() {
    await this.loadTrial();
    await Promise.all([this.fetchCoverage(), this.fetchTracks(), this.fetchRobots(), this.fetchEvents(),
                       this.fetchMap(), this.fetchFsm()]);
  }
}
