// Follows /api/stream (server-sent events): each update names the stamps of
// every resource; what changed is fetched (Loader) and drawn as it arrives.

export const MAP_UPDATE_MS = 1000;  // coverage map and FSM bins: whole documents, refreshed at most this often

export class UpdateStream {
  // `scheduleRender()` draws at the next frame; `onDisconnect()` shows the
  // stream is reconnecting.
  constructor(state, loader, { scheduleRender, onDisconnect }) {
    Object.assign(this, { state, loader, scheduleRender, onDisconnect });
    this.refreshing = false;    // a refresh runs
    this.pendingUpdate = null;  // the newest update that arrived meanwhile
  }

  connect() {
    const source = new EventSource("/api/stream");
    source.addEventListener("update", (ev) => this.onUpdate(JSON.parse(ev.data)));
    source.onerror = this.onDisconnect;
  }

  // One update from the stream: fetch what changed. Updates arriving while a
  // refresh runs are merged into one follow-up refresh.
  async onUpdate(msg) {
    const state = this.state;
    if (this.refreshing) {
      this.pendingUpdate = msg;
      return;
    }
    this.refreshing = true;
    try {
      if (msg.epoch !== state.epoch) {
        await this.loader.loadAll();
      } else {
        await this.fetchChanged(msg);
      }
      state.updates++;
      state.lastUpdateMs = Date.now();
      state.error = "";
    } catch (e) {
      state.error = String(e.message || e);
    } finally {
      this.refreshing = false;
    }
    this.scheduleRender();
    if (this.pendingUpdate) {
      const next = this.pendingUpdate;
      this.pendingUpdate = null;
      this.onUpdate(next);
    }
  }

  async fetchChanged(msg) {
    const state = this.state;
    const loader = this.loader;
    const s = msg.stamps;
    state.live = msg.live;
    state.tEnd = Math.max(state.tEnd, msg.t_end_s);
    // Every changed resource is fetched at once and drawn as soon as it
    // arrives (the small, latency-critical ones are not held up by the rest).
    const jobs = [];
    const job = (p) => jobs.push(p.then(this.scheduleRender));
    if (s.events !== state.eventsStamp) job(loader.fetchEvents());
    if (s.coverage !== state.coverage.stamp) job(loader.fetchCoverage());
    if (s.trial !== state.trialStamp) job(loader.loadTrial());
    if (s.robots !== state.robotsStamp) job(loader.fetchRobots());
    if (s.tracks !== state.tracksStamp) job(loader.fetchTracks());
    const now = performance.now();
    if (s.coverage !== state.mapStamp && now - loader.lastMapFetch > MAP_UPDATE_MS) job(loader.fetchMap());
    if (s.fsm !== state.fsmStamp && now - loader.lastFsmFetch > MAP_UPDATE_MS) job(loader.fetchFsm());
    await Promise.all(jobs);
    state.trialStamp = s.trial;
    state.eventsStamp = s.events;
    if (s.coverage !== state.mapStamp || s.fsm !== state.fsmStamp) {
      // Throttled: come back for the whole-document resources later.
      setTimeout(() => this.onUpdate({ ...msg, epoch: state.epoch }), MAP_UPDATE_MS);
    }
  }
}
