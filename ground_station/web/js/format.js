// Small pure helpers shared by the panels: number text, robot order and
// colours, flat path arrays, canvas sizing.

export function fmt(v, digits, suffix = "") {
  return v === null || v === undefined || Number.isNaN(v) ? "-" : `${Number(v).toFixed(digits)}${suffix}`;
}

// Natural order: epuck2 before epuck10.
export const byId = (a, b) => a.localeCompare(b, undefined, { numeric: true });

// A robot's colour: its place in the trial's robot list on a golden-angle hue wheel.
export function robotColour(trial, id) {
  const ids = trial ? trial.robots : [];
  const k = Math.max(0, ids.indexOf(id));
  return `hsl(${(k * 137.5) % 360}, 70%, 42%)`;
}

// The last index of a flat [t,x,y,...] array with t <= tmax (-1 if none).
export function lastAtOrBefore(flat, tmax) {
  let lo = 0, hi = flat.length / 3 - 1, best = -1;
  while (lo <= hi) {
    const mid = (lo + hi) >> 1;
    if (flat[3 * mid] <= tmax) { best = mid; lo = mid + 1; } else hi = mid - 1;
  }
  return best;
}

// Sizes the canvas's backing store to its CSS size; returns the device pixel ratio.
export function fitCanvas(canvas) {
  const dpr = window.devicePixelRatio || 1;
  const w = Math.round(canvas.clientWidth * dpr), h = Math.round(canvas.clientHeight * dpr);
  if (canvas.width !== w || canvas.height !== h) {
    canvas.width = w;
    canvas.height = h;
  }
  return dpr;
}
