// The event log: the newest 300 events up to the slider's time, newest first;
// events that just arrived are marked.

export class EventsPanel {
  constructor(table, count, state) {
    this.body = table.tBodies[0];
    this.count = count;
    this.state = state;
    this.key = "";  // what was last drawn
  }

  clear() {
    this.body.replaceChildren();
  }

  draw(t) {
    const state = this.state;
    let shownUpTo = state.events.length;
    if (state.sliderT !== null) {
      shownUpTo = 0;
      while (shownUpTo < state.events.length && state.events[shownUpTo].t_s <= t + 1e-6) shownUpTo++;
    }
    const key = `${state.epoch}:${state.eventsLastId}:${shownUpTo}`;
    if (key === this.key) return;
    this.key = key;
    // Following the end shows everything received; scrubbing shows what had happened by t.
    const shown = state.events.slice(0, shownUpTo).slice(-300).reverse();
    const fresh = new Set(state.freshEvents || []);
    state.freshEvents = [];
    this.body.replaceChildren(...shown.map((e) => {
      const tr = document.createElement("tr");
      tr.dataset.id = e.id;
      if (fresh.has(e.id)) tr.className = "new";
      for (const text of [e.t_s.toFixed(2), e.robot_id, e.kind.toLowerCase().replace(/_/g, " "), (e.obstacle_kind || "").toLowerCase(), e.detail]) {
        const td = document.createElement("td");
        td.textContent = text;
        tr.append(td);
      }
      return tr;
    }));
    this.count.textContent = `(${shown.length} shown of ${state.eventsTotal})`;
  }
}
