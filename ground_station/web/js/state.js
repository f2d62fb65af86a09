// What the page holds of the trial (fetched documents and their stamps) and
// how it is viewed (slider, ghost, counters the browser test reads). One
// object, made by newState() and handed to whoever reads or fills it.

function emptyData() {
  return {
    coverage: { t: [], c: [], stamp: 0, t95: null, target: 0.95, now: 0 },
    tracks: {},        // robot -> {truth: [t,x,y,...], odom: [...], head: [t,x,y,yaw]}
    tracksStamp: 0,
    robots: [],
    robotsStamp: -1,
    events: [],
    eventsLastId: 0,
    eventsTotal: 0,
    fsm: null,
    fsmStamp: -1,
    map: null,
    mapStamp: -1,
  };
}

export function newState() {
  return {
    epoch: -1,
    trial: null,
    live: false,
    tEnd: 0,
    ...emptyData(),
    sliderT: null,     // null: follow the end
    ghost: "se2",
    updates: 0,
    renders: 0,
    lastUpdateMs: 0,
    error: "",
  };
}

// Forgets every fetched document (a new epoch: the server rebuilt its model).
export function clearData(state) {
  Object.assign(state, emptyData());
}

// The trial time (s) the panels show.
export function viewT(state) {
  return state.sliderT === null ? state.tEnd : Math.min(state.sliderT, state.tEnd);
}

// C at trial time t: the last series point at or before t.
export function coverageAt(state, t) {
  const ts = state.coverage.t;
  if (ts.length === 0) return state.coverage.now || 0;
  let lo = 0, hi = ts.length - 1;
  if (t < ts[0]) return 0;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (ts[mid] <= t) lo = mid; else hi = mid - 1;
  }
  return state.coverage.c[lo];
}
