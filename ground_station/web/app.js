// swarm dashboard page: fetches the JSON endpoints of the ground station's
// dashboard server, listens to /api/stream (server-sent events) for changes
// and fetches only what is newer than what it holds. Everything it draws was
// downsampled by the server (README.md "What is downsampled").
//
// Panels: arena canvas (coverage map by first-covered time, truth paths,
// aligned dead-reckoning ghosts), coverage chart (Chart.js), robots table,
// FSM timeline canvas, event log. The time slider scrubs all of them.
// This module wires them together: js/state.js holds what the page knows,
// js/loader.js fetches it, js/updates.js follows the stream, one module per
// panel draws. window.dashboard exposes the state for the browser test.

import { ArenaPanel } from "./js/arena_panel.js";
import { CoverageChart } from "./js/coverage_chart.js";
import { EventsPanel } from "./js/events_panel.js";
import { fmt } from "./js/format.js";
import { FsmPanel } from "./js/fsm_panel.js";
import { Loader } from "./js/loader.js";
import { RobotsTable } from "./js/robots_table.js";
import { coverageAt, newState, viewT } from "./js/state.js";
import { UpdateStream } from "./js/updates.js";

const $ = (id) => document.getElementById(id);

class Dashboard {
  constructor() {
    this.state = newState();
    this.charts = {};
    this.renderQueued = false;
    const state = this.state;
    this.events = new EventsPanel($("events"), $("events-count"), state);
    this.fsm = new FsmPanel($("fsm"), $("fsm-legend"), state);
    this.panels = [
      ["arena", new ArenaPanel($("arena"), state)],
      ["chart", new CoverageChart($("coverage-chart"), state, this.charts)],
      ["table", new RobotsTable($("robots"), state)],
      ["fsm", this.fsm],
      ["events", this.events],
    ];
    this.loader = new Loader(state, {
      fsmBins: () => this.fsm.binsWanted(),
      onClear: () => this.events.clear(),
      setTrialId: (text) => { $("trial-id").textContent = text; },
    });
    this.scheduleRender = this.scheduleRender.bind(this);
    this.stream = new UpdateStream(state, this.loader, {
      scheduleRender: this.scheduleRender,
      onDisconnect: () => {
        $("status").textContent = "reconnecting";
        $("status").className = "badge error";
      },
    });
  }

  scheduleRender() {
    if (this.renderQueued) return;
    this.renderQueued = true;
    requestAnimationFrame(() => {
      this.renderQueued = false;
      this.render();
    });
  }

  render() {
    const state = this.state;
    state.renders++;
    const t = viewT(state);
    const slider = $("slider");
    slider.max = state.tEnd.toFixed(2);
    if (state.sliderT === null) slider.value = state.tEnd.toFixed(2);
    $("slider-label").textContent = `t = ${t.toFixed(2)} s`;
    $("follow").checked = state.sliderT === null;
    $("t-end").textContent = state.tEnd.toFixed(1);
    const status = $("status");
    status.textContent = state.live ? "live" : "finished";
    status.className = `badge ${state.live ? "live" : "finished"}`;
    $("coverage-value").textContent = fmt(100 * coverageAt(state, t), 1, " %");
    $("t95-value").textContent = state.coverage.t95 === null ? "not reached" : `${state.coverage.t95.toFixed(1)} s`;
    $("message").textContent = window.SWARM_CHART_MISSING || state.error || "";
    // Per-panel draw times (ms), read by the browser test.
    const timing = {};
    for (const [name, panel] of this.panels) {
      const t0 = performance.now();
      panel.draw(t);
      timing[name] = performance.now() - t0;
    }
    state.timing = timing;
  }

  setupControls() {
    const state = this.state;
    $("slider").addEventListener("input", (ev) => {
      const v = Number(ev.target.value);
      state.sliderT = v >= state.tEnd - 1e-6 && state.live ? null : v;
      this.scheduleRender();
    });
    $("follow").addEventListener("change", (ev) => {
      state.sliderT = ev.target.checked ? null : viewT(state);
      this.scheduleRender();
    });
    $("ghost").addEventListener("change", (ev) => {
      state.ghost = ev.target.value;
      this.scheduleRender();
    });
    window.addEventListener("resize", this.scheduleRender);
  }

  async start() {
    this.setupControls();
    try {
      await this.loader.loadAll();
      this.state.ready = true;
    } catch (e) {
      this.state.error = String(e.message || e);
    }
    this.scheduleRender();
    this.stream.connect();
  }
}

const dashboard = new Dashboard();
window.dashboard = {
  state: dashboard.state,
  charts: dashboard.charts,
  viewT: () => viewT(dashboard.state),
  coverageAt: (t) => coverageAt(dashboard.state, t),
};
dashboard.start();
