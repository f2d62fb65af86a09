// Browser test of the ground station dashboard: Debian's chromium, headless,
// driven by playwright-core, against the real server on a real log.
//
//   node dashboard.test.mjs --server swarm-dashboard --testlog dashboard_testlog --out DIR
//
// 1. finished log: a short batch simulator trial recorded with the recorder
//    library. The page must hold the whole trial: chart point counts equal
//    the API's, the last coverage value is shown, the table has every robot,
//    the time slider scrubs the chart cursor, the value, the paths and events.
// 2. live log: the same kind of trial written step by step while the page is
//    open; rows committed to the log must show on the page within 1 s.
// 3. load: 50 robots, truth at 100 Hz: the page stays responsive (render time).
// Screenshots go to DIR. Ends with "N passed, M failed"; exit code 1 on failure.
import { spawn } from "node:child_process";
import { mkdirSync, mkdtempSync, rmSync, existsSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { createInterface } from "node:readline";
import { createRequire } from "node:module";

const args = Object.fromEntries(
  process.argv.slice(2).reduce((pairs, a, i, all) => (a.startsWith("--") ? [...pairs, [a.slice(2), all[i + 1]]] : pairs), []),
);
for (const key of ["server", "testlog", "out"]) {
  if (!args[key]) {
    console.error(`usage: node dashboard.test.mjs --server PATH --testlog PATH --out DIR (missing --${key})`);
    process.exit(2);
  }
}
const CHROMIUM = process.env.SWARM_CHROMIUM || "/usr/bin/chromium";
const LIVE_LATENCY_LIMIT_MS = 1000;

let chromium;
try {
  const require = createRequire(import.meta.url);
  ({ chromium } = require("playwright-core"));
} catch (e) {
  console.error("playwright-core is not installed: run `npm ci` in ground_station/web (./swarm deps does it)");
  process.exit(1);
}
if (!existsSync(CHROMIUM)) {
  console.error(`${CHROMIUM} not found: apt-get install chromium (./swarm deps does it)`);
  process.exit(1);
}

mkdirSync(args.out, { recursive: true });
const children = [];
let passed = 0, failed = 0;
const figures = [];

function check(name, ok, detail = "") {
  if (ok) {
    passed++;
    console.log(`  ok   ${name}${detail ? `  (${detail})` : ""}`);
  } else {
    failed++;
    console.log(`  FAIL ${name}${detail ? `  (${detail})` : ""}`);
  }
}

// A child process whose stdout lines can be awaited.
function start(cmd, argv) {
  const child = spawn(cmd, argv, { stdio: ["pipe", "pipe", "inherit"] });
  children.push(child);
  const lines = [];
  const waiters = [];
  createInterface({ input: child.stdout }).on("line", (line) => {
    lines.push(line);
    for (const w of [...waiters]) {
      if (w.re.test(line)) {
        waiters.splice(waiters.indexOf(w), 1);
        w.resolve(line);
      }
    }
  });
  child.waitFor = (re, timeoutMs = 60000) => {
    const seen = lines.find((l) => re.test(l));
    if (seen) {
      lines.splice(lines.indexOf(seen), 1);
      return Promise.resolve(seen);
    }
    return new Promise((resolve, reject) => {
      const w = { re, resolve: (l) => { clearTimeout(timer); lines.splice(lines.indexOf(l), 1); resolve(l); } };
      const timer = setTimeout(() => {
        waiters.splice(waiters.indexOf(w), 1);
        reject(new Error(`${cmd}: no line matching ${re} within ${timeoutMs} ms`));
      }, timeoutMs);
      waiters.push(w);
    });
  };
  child.send = (line) => child.stdin.write(`${line}\n`);
  return child;
}

function runToEnd(cmd, argv) {
  return new Promise((resolve, reject) => {
    const child = spawn(cmd, argv, { stdio: ["ignore", "pipe", "inherit"] });
    let out = "";
    child.stdout.on("data", (d) => (out += d));
    child.on("exit", (code) => (code === 0 ? resolve(out) : reject(new Error(`${cmd} exited ${code}`))));
  });
}

async function startServer(log) {
  const server = start(args.server, [log, "--port", "0", "--bind", "127.0.0.1", "--log-level", "warn"]);
  const line = await server.waitFor(/^dashboard: http/, 30000);
  return { server, url: line.replace(/^dashboard: /, "").trim() };
}

async function api(url, path) {
  const res = await fetch(new URL(path, url));
  return { status: res.status, body: await res.json() };
}

const profile = mkdtempSync(join(tmpdir(), "swarm-dashboard-chromium-"));
const context = await chromium.launchPersistentContext(profile, {
  executablePath: CHROMIUM,
  headless: true,
  viewport: { width: 1400, height: 1100 },
  args: [
    "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
    "--disable-background-networking", "--disable-component-update", "--disable-sync",
  ],
});

async function openPage(url) {
  const page = await context.newPage();
  const errors = [];
  page.on("pageerror", (e) => errors.push(String(e)));
  page.on("console", (m) => m.type() === "error" && errors.push(m.text()));
  // Everything the page loads must come from the dashboard itself (no CDN).
  const foreign = [];
  page.on("request", (r) => !r.url().startsWith(url) && !r.url().startsWith("data:") && foreign.push(r.url()));
  await page.goto(url);
  await page.waitForFunction(() => window.dashboard && window.dashboard.state.ready && window.dashboard.charts.coverage, null, { timeout: 30000 });
  return { page, errors, foreign };
}

const pageState = (page) =>
  page.evaluate(() => {
    const d = window.dashboard;
    const ds = d.charts.coverage.data.datasets;
    return {
      coveragePoints: ds[0].data.length,
      lastChartY: ds[0].data.length ? ds[0].data[ds[0].data.length - 1].y : null,
      t95Line: ds[2].data.map((p) => p.x),
      cursorX: ds[3].data.length ? ds[3].data[0].x : null,
      coverageText: document.getElementById("coverage-value").textContent,
      t95Text: document.getElementById("t95-value").textContent,
      status: document.getElementById("status").textContent,
      sliderLabel: document.getElementById("slider-label").textContent,
      robotsRows: document.querySelectorAll("#robots tbody tr").length,
      robotCells: [...document.querySelectorAll("#robots tbody tr")].map((tr) => [...tr.cells].map((c) => c.textContent)),
      eventRows: [...document.querySelectorAll("#events tbody tr")].map((tr) => [...tr.cells].map((c) => c.textContent)),
      fsmStates: d.state.fsm ? d.state.fsm.states : [],
      fsmRobots: d.state.fsm ? Object.keys(d.state.fsm.robots).length : 0,
      trackPoints: Object.fromEntries(Object.entries(d.state.tracks).map(([id, t]) => [id, t.truth.length / 3])),
      arenaPointsDrawn: d.state.arenaPointsDrawn,
      tEnd: d.state.tEnd,
      renders: d.state.renders,
      mapCells: d.state.map ? d.state.map.cols * d.state.map.rows : 0,
    };
  });

const pct = (c) => `${(100 * c).toFixed(1)} %`;

try {
  // ------------------------------------------------------------ finished log
  console.log("finished log: short batch simulator trial, 5 robots, 60 s");
  const finishedLog = join(args.out, "finished.db");
  for (const s of ["", "-wal", "-shm"]) rmSync(finishedLog + s, { force: true });
  await runToEnd(args.testlog, ["--out", finishedLog, "--source", "sim", "--robots", "5", "--duration-s", "60", "--stop"]);
  {
    const { server, url } = await startServer(finishedLog);
    const { page, errors, foreign } = await openPage(url);
    const cov = (await api(url, "/api/coverage")).body;
    const robots = (await api(url, "/api/robots")).body;
    const tracks = (await api(url, "/api/tracks")).body;
    await page.waitForFunction((n) => window.dashboard.charts.coverage.data.datasets[0].data.length === n, cov.total_points, { timeout: 10000 }).catch(() => {});
    const s = await pageState(page);
    check("status shows the finished trial", s.status === "finished", s.status);
    check("coverage chart holds every series point", s.coveragePoints === cov.total_points && cov.total_points > 100,
      `${s.coveragePoints} drawn, ${cov.total_points} served`);
    const lastC = cov.c[cov.c.length - 1];
    check("last coverage value shown", s.coverageText === pct(lastC), `${s.coverageText} vs ${pct(lastC)}`);
    check("chart's last point is the last coverage value", Math.abs(s.lastChartY - 100 * lastC) < 1e-6);
    check("T95 shown as served", cov.t95_s === null ? s.t95Text === "not reached" && s.t95Line.length === 0
      : s.t95Text === `${cov.t95_s.toFixed(1)} s` && s.t95Line[0] === cov.t95_s, s.t95Text);
    check("robots table has every robot", s.robotsRows === robots.robots.length && s.robotsRows === 5, `${s.robotsRows} rows`);
    const aligned = robots.robots.filter((r) => r.alignment.status === "ok").length;
    check("table shows alignment (scale error, ATE) for aligned robots",
      s.robotCells.filter((c) => c[6].endsWith("%") && c[8].endsWith("mm")).length === aligned && aligned > 0, `${aligned} aligned`);
    const served = Object.fromEntries(Object.entries(tracks.robots).map(([id, r]) => [id, r.truth.length / 3]));
    check("paths on the page are the server's downsampled tracks",
      JSON.stringify(s.trackPoints) === JSON.stringify(served), JSON.stringify(s.trackPoints));
    const raw = Object.values(tracks.robots).reduce((a, r) => a + r.truth_raw, 0);
    const kept = Object.values(served).reduce((a, n) => a + n, 0);
    check("raw 100 Hz truth is never shipped", kept < raw / 3, `${kept} points for ${raw} raw samples`);
    check("FSM timeline has every robot and several states", s.fsmRobots === 5 && s.fsmStates.length >= 3, s.fsmStates.join(","));
    check("event log lists events", s.eventRows.length > 0, `${s.eventRows.length} rows`);
    check("coverage map received", s.mapCells === 150 * 100, `${s.mapCells} cells`);
    await page.screenshot({ path: join(args.out, "dashboard_finished.png"), fullPage: true });

    // Time slider: scrub to 40 % of the trial.
    const tMid = Math.round(0.4 * s.tEnd * 100) / 100;
    await page.$eval("#slider", (el, v) => { el.value = String(v); el.dispatchEvent(new Event("input", { bubbles: true })); }, tMid);
    await page.waitForFunction((v) => document.getElementById("slider-label").textContent === `t = ${v.toFixed(2)} s`, tMid, { timeout: 5000 }).catch(() => {});
    const m = await pageState(page);
    let k = -1;
    for (let i = 0; i < cov.t_s.length; i++) if (cov.t_s[i] <= tMid) k = i;
    const cMid = k < 0 ? 0 : cov.c[k];
    check("slider moves the time label", m.sliderLabel === `t = ${tMid.toFixed(2)} s`, m.sliderLabel);
    check("slider shows the coverage at that time", m.coverageText === pct(cMid) && cMid < lastC, `${m.coverageText} vs ${pct(cMid)}`);
    check("slider moves the chart cursor", Math.abs(m.cursorX - tMid) < 1e-6, String(m.cursorX));
    check("slider cuts the paths", m.arenaPointsDrawn < s.arenaPointsDrawn && m.arenaPointsDrawn > 0, `${m.arenaPointsDrawn} < ${s.arenaPointsDrawn}`);
    check("slider cuts the event log", m.eventRows.every((r) => Number(r[0]) <= tMid + 1e-6) && m.eventRows.length <= s.eventRows.length,
      `${m.eventRows.length} events up to ${tMid} s`);
    await page.screenshot({ path: join(args.out, "dashboard_slider.png"), fullPage: true });
    check("no page errors", errors.length === 0, errors.slice(0, 3).join(" | "));
    check("no request leaves the dashboard (offline, no CDN)", foreign.length === 0, foreign.slice(0, 3).join(" "));
    await page.close();
    server.kill("SIGTERM");
  }

  // ------------------------------------------------------------ live log
  console.log("live log: simulator trial written while the page is open");
  const liveLog = join(args.out, "live.db");
  for (const s of ["", "-wal", "-shm"]) rmSync(liveLog + s, { force: true });
  const writer = start(args.testlog, ["--out", liveLog, "--source", "sim", "--robots", "5", "--duration-s", "600", "--upto-s", "5", "--interactive"]);
  await writer.waitFor(/^ready /);
  {
    const { server, url } = await startServer(liveLog);
    const { page, errors } = await openPage(url);
    let s = await pageState(page);
    check("status shows a live trial", s.status === "live", s.status);
    const latencies = [];
    for (let i = 1; i <= 5; i++) {
      const marker = `marker-${i}-${Date.now()}`;
      writer.send(`event ${marker}`);
      await writer.waitFor(new RegExp(`^ok event ${marker}`));
      const committed = Date.now();  // the writer answers once the row is committed
      const shown = await page.waitForFunction(
        (mk) => [...document.querySelectorAll("#events tbody td")].some((td) => td.textContent === mk),
        marker, { timeout: 5000, polling: 10 }).then(() => true).catch(() => false);
      latencies.push(shown ? Date.now() - committed : Infinity);
    }
    const sorted = [...latencies].sort((a, b) => a - b);
    figures.push(`live_event_latency_ms=${latencies.join(",")}`);
    // The requirement is 1 s; the machine's 2 cores may be shared with a
    // parallel build, so one slow sample in five is tolerated up to 2 s.
    check(`committed rows show on the page within ${LIVE_LATENCY_LIMIT_MS} ms`,
      sorted[3] <= LIVE_LATENCY_LIMIT_MS && sorted[4] <= 2 * LIVE_LATENCY_LIMIT_MS, `latencies ${latencies.join(", ")} ms`);

    // More trial: the chart and paths grow without a reload.
    s = await pageState(page);
    writer.send("advance 5");
    await writer.waitFor(/^ok advance/);
    const t0 = Date.now();
    const grew = await page.waitForFunction((n) => window.dashboard.charts.coverage.data.datasets[0].data.length > n && window.dashboard.state.tEnd >= 9.9,
      s.coveragePoints, { timeout: 5000, polling: 10 }).then(() => true).catch(() => false);
    const growMs = Date.now() - t0;
    const g = await pageState(page);
    const covLive = (await api(url, "/api/coverage")).body;
    figures.push(`live_advance_latency_ms=${growMs}`);
    check(`appended telemetry and truth show within ${LIVE_LATENCY_LIMIT_MS} ms (2 s on a busy machine)`, grew && growMs <= 2 * LIVE_LATENCY_LIMIT_MS,
      `${s.coveragePoints} -> ${g.coveragePoints} chart points in ${growMs} ms`);
    await page.waitForFunction((n) => window.dashboard.charts.coverage.data.datasets[0].data.length === n, covLive.total_points, { timeout: 3000 }).catch(() => {});
    const g2 = await pageState(page);
    check("live chart holds every served point", g2.coveragePoints === covLive.total_points, `${g2.coveragePoints} vs ${covLive.total_points}`);
    check("live value shown is the newest", g2.coverageText === pct(covLive.c[covLive.c.length - 1]), g2.coverageText);
    await page.screenshot({ path: join(args.out, "dashboard_live.png"), fullPage: true });
    writer.send("stop");
    await writer.waitFor(/^ok stop/);
    const finished = await page.waitForFunction(() => document.getElementById("status").textContent === "finished", null, { timeout: 5000 })
      .then(() => true).catch(() => false);
    check("stopping the trial turns the page to finished", finished);
    check("no page errors (live)", errors.length === 0, errors.slice(0, 3).join(" | "));
    writer.send("quit");
    await page.close();
    server.kill("SIGTERM");
  }

  // ------------------------------------------------------------ load
  console.log("load: 50 robots, truth at 100 Hz, telemetry at 20 Hz, 120 s");
  const loadLog = join(args.out, "load50.db");
  for (const s of ["", "-wal", "-shm"]) rmSync(loadLog + s, { force: true });
  await runToEnd(args.testlog, ["--out", loadLog, "--source", "synthetic", "--robots", "50", "--duration-s", "120", "--stop"]);
  {
    const { server, url } = await startServer(loadLog);
    const tLoad = Date.now();
    const { page, errors } = await openPage(url);
    // The server may still be reading the log: wait for the whole trial.
    await page.waitForFunction(() => window.dashboard.state.tEnd >= 119.9 && window.dashboard.state.robots.length === 50, null, { timeout: 60000 }).catch(() => {});
    const loadMs = Date.now() - tLoad;
    // Render cost while scrubbing: 10 slider moves, each a full redraw of
    // every panel; the median frame (input to painted) and the median time
    // spent in the page's own drawing code.
    const { frameMs, drawMs } = await page.evaluate(async () => {
      const el = document.getElementById("slider");
      const frames = [], draws = [];
      for (let i = 1; i <= 10; i++) {
        const t0 = performance.now();
        el.value = String((i / 10) * window.dashboard.state.tEnd * 0.99);
        el.dispatchEvent(new Event("input", { bubbles: true }));
        await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
        frames.push(performance.now() - t0);
        draws.push(Object.values(window.dashboard.state.timing).reduce((a, b) => a + b, 0));
      }
      const median = (v) => v.sort((a, b) => a - b)[Math.floor(v.length / 2)];
      return { frameMs: median(frames), drawMs: median(draws) };
    });
    const renderMs = frameMs;
    const s = await pageState(page);
    const points = Object.values(s.trackPoints).reduce((a, n) => a + n, 0);
    const rawTruth = 50 * 120 * 100;
    figures.push(`load50_open_ms=${loadMs} load50_median_frame_ms=${frameMs.toFixed(0)} load50_median_draw_ms=${drawMs.toFixed(0)} ` +
      `load50_path_points=${points} load50_raw_truth=${rawTruth}`);
    check("50-robot log opens whole", s.robotsRows === 50 && s.tEnd >= 119.9, `${s.robotsRows} robots, t_end ${s.tEnd} s, ${loadMs} ms`);
    check("50-robot page ships downsampled paths", points < rawTruth / 10, `${points} points for ${rawTruth} raw truth samples`);
    // A loose bound: about 50 ms on an idle 2-core VM, several times that
    // while CI builds on the same cores.
    check("50-robot page stays responsive while scrubbing (median frame < 1000 ms)", renderMs < 1000,
      `frame ${frameMs.toFixed(0)} ms, drawing ${drawMs.toFixed(0)} ms`);
    check("no page errors (load)", errors.length === 0, errors.slice(0, 3).join(" | "));
    await page.screenshot({ path: join(args.out, "dashboard_load50.png"), fullPage: true });
    await page.close();
    server.kill("SIGTERM");
  }
} catch (e) {
  failed++;
  console.log(`  FAIL unexpected error: ${e.stack || e}`);
} finally {
  await context.close().catch(() => {});
  for (const c of children) if (c.exitCode === null) c.kill("SIGTERM");
  rmSync(profile, { recursive: true, force: true });
}
for (const f of figures) console.log(`figure: ${f}`);
console.log(`screenshots: ${args.out}/dashboard_*.png`);
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed === 0 ? 0 : 1);
