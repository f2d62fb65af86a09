#!/usr/bin/env node
// The MCAP writer behind `swarm-gs export LOG --mcap OUT` (run by swarm-gs,
// which first copies the log and computes the analysis inputs; see
// ground_station/export/export_inputs.h). Uses the official libraries:
// @mcap/core (writer, chunked and indexed), sql.js (SQLite in WebAssembly),
// @foxglove/omgidl-serialization (CDR from the project's IDL), the Foxglove
// well-known JSON schemas (@foxglove/schemas) and @foxglove/wasm-zstd (chunks).
//
//   node export.mjs --db LOG_COPY --analysis analysis.json --grid coverage_grid.bin --out OUT.mcap
//                   [--idl idl/swarm.idl] [--topics a,b/*] [--from-s S] [--to-s S] [--no-progress]
//
// Channels (log time = trial time tau, ns since START; rows before START at 0;
// publish time = the recorder's receive time, ns since the epoch):
//   swarm/telemetry swarm/events swarm/status swarm/trial mocap/pose
//                            every row of its table, CDR, schema = the IDL (omgidl)
//   /arena                   foxglove.SceneUpdate: the arena polygon (frame "arena")
//   /coverage/map            foxglove.Grid: the coverage grid (0 outside, 1 free, 2 covered, 3 wall-clearance band)
//   /coverage                swarm.Coverage JSON {coverage}: C(t), [0, 1]
//   /tf                      foxglove.FrameTransforms: arena -> <robot> (truth),
//                            arena -> <robot>/dead_reckoning (odometry, SE(2)-aligned)
//   /robots/<id>/truth       foxglove.PoseInFrame in "arena" (each valid mocap pose)
//   /robots/<id>/dead_reckoning  foxglove.PoseInFrame in "arena" (each telemetry pose, SE(2)-aligned)
//   /robots/<id>/error       swarm.PositionError JSON {position_error_m} after the SE(2) fit
//   /events                  foxglove.Log: every event row
import fs from "node:fs";
import { createRequire } from "node:module";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { parseArgs } from "node:util";
import initSqlJs from "sql.js";
import { McapWriter } from "@mcap/core";
import { MessageWriter } from "@foxglove/omgidl-serialization";
import zstd from "@foxglove/wasm-zstd";
import { DEFAULT_IDL, Idl, RECORDED_TOPICS, TrialClock, logTime, rowToMessage, selectSql } from "./rows.mjs";

const require = createRequire(import.meta.url);
const foxgloveSchemas = require("@foxglove/schemas/jsonschema");

export const JSON_SCHEMAS = {
  "swarm.Coverage": {
    title: "swarm.Coverage",
    description: "Coverage C(t): fraction of the coverable area's cells (the arena minus the wall-clearance band) swept by a robot body (docs/design.md section 9)",
    type: "object",
    properties: { coverage: { type: "number", minimum: 0, maximum: 1 } },
    required: ["coverage"],
  },
  "swarm.PositionError": {
    title: "swarm.PositionError",
    description: "Distance between a robot's dead-reckoned position, SE(2)-aligned to truth, and its truth, metres",
    type: "object",
    properties: { position_error_m: { type: "number", minimum: 0 } },
    required: ["position_error_m"],
  },
};

export function jsonSchema(name) {
  if (JSON_SCHEMAS[name]) return JSON_SCHEMAS[name];
  const s = foxgloveSchemas[name.replace(/^foxglove\./, "")];
  if (!s) throw new Error(`no JSON schema ${name}`);
  return s;
}

function fail(message) {
  process.stderr.write(`export: ${message}\n`);
  process.exit(1);
}

// --topics: exact channel topics, or prefixes ending in '*'.
function topicFilter(spec) {
  if (!spec) return () => true;
  const items = spec.split(",").map((s) => s.trim()).filter((s) => s);
  return (topic) => items.some((i) => (i.endsWith("*") ? topic.startsWith(i.slice(0, -1)) : topic === i));
}

// A file the writer appends to.
class FileWritable {
  constructor(path) {
    this.fd = fs.openSync(path, "w");
    this.pos = 0n;
  }
  position() {
    return this.pos;
  }
  async write(buffer) {
    fs.writeSync(this.fd, buffer);
    this.pos += BigInt(buffer.byteLength);
  }
  close() {
    fs.closeSync(this.fd);
  }
}

class Progress {
  constructor(total, enabled) {
    this.total = Math.max(1, total);
    this.done = 0;
    this.enabled = enabled;
    this.shown = -1;
    this.t0 = Date.now();
  }
  step(n = 1) {
    this.done += n;
    const pct = Math.floor((100 * this.done) / this.total);
    if (this.enabled && pct !== this.shown) {
      this.shown = pct;
      const bar = "#".repeat(Math.floor(pct / 100 * 30)).padEnd(30, ".");
      const s = ((Date.now() - this.t0) / 1000).toFixed(1);
      process.stderr.write(`\r[${bar}] ${this.done}/${this.total} rows ${pct}% ${s} s`);
    }
  }
  end() {
    if (this.enabled) process.stderr.write("\n");
  }
}

const stamp = (ns) => ({ sec: Number(ns / 1000000000n), nsec: Number(ns % 1000000000n) });
const yawQuat = (yaw) => ({ x: 0, y: 0, z: Math.sin(yaw / 2), w: Math.cos(yaw / 2) });
const secToNs = (s) => BigInt(Math.round(s * 1e9));
const LOG_LEVEL = { FAULT: 4, AGENT_LOST: 3 };  // foxglove.LogLevel: 2 INFO, 3 WARNING, 4 ERROR

// The aligned (arena-frame) pose of an odometry pose: o ~ R p + t, so
// p = R^T (o - t) and yaw_arena = yaw_odom - rotation (analysis/alignment.h).
function alignPose(se2, x, y, yaw) {
  const c = Math.cos(se2.rotation_rad), s = Math.sin(se2.rotation_rad);
  const dx = x - se2.tx_m, dy = y - se2.ty_m;
  return { x: c * dx + s * dy, y: -s * dx + c * dy, yaw: yaw - se2.rotation_rad };
}

function arenaScene(arena, ts) {
  const line = (poly, color) => ({
    type: 0, pose: { position: { x: 0, y: 0, z: 0 }, orientation: { x: 0, y: 0, z: 0, w: 1 } },
    thickness: 0.01, scale_invariant: false,
    points: [...poly, poly[0]].map(([x, y]) => ({ x, y, z: 0 })),
    color, colors: [], indices: [],
  });
  return {
    deletions: [],
    entities: [{
      timestamp: ts, frame_id: "arena", id: "arena", lifetime: { sec: 0, nsec: 0 }, frame_locked: true,
      metadata: [], arrows: [], cubes: [], spheres: [], cylinders: [],
      lines: [line(arena.outer, { r: 0.1, g: 0.1, b: 0.1, a: 1 }), ...arena.holes.map((h) => line(h, { r: 0.6, g: 0.1, b: 0.1, a: 1 }))],
      triangles: [], texts: [], models: [],
    }],
  };
}

export async function exportMcap(opts) {
  const analysis = JSON.parse(fs.readFileSync(opts.analysis, "utf8"));
  const idl = new Idl(opts.idl ?? DEFAULT_IDL);
  const clock = new TrialClock(analysis);
  const keep = topicFilter(opts.topics);
  const fromNs = opts.fromS === undefined ? undefined : secToNs(opts.fromS);
  const toNs = opts.toS === undefined ? undefined : secToNs(opts.toS);
  const inWindow = (tau) => (fromNs === undefined || tau >= fromNs) && (toNs === undefined || tau <= toNs);

  const SQL = await initSqlJs();
  let db;
  try {
    db = new SQL.Database(fs.readFileSync(opts.db));
    db.exec("SELECT count(*) FROM trial");
  } catch (e) {
    throw new Error(`${opts.db}: not a readable trial log: ${e.message}`);
  }
  const count = (table) => db.exec(`SELECT count(*) FROM ${table}`)[0].values[0][0];

  // Written as OUT.part and renamed at the end: an interrupted export leaves no
  // file that looks complete.
  const out = new FileWritable(`${opts.out}.part`);
  await zstd.isLoaded;
  const writer = new McapWriter({
    compressChunk: (data) => ({ compression: "zstd", compressedData: zstd.compress(data, 3) }),
    writable: out, useStatistics: true, useChunks: true, useChunkIndex: true, useMessageIndex: true,
    useSummaryOffsets: true, useMetadataIndex: true, repeatSchemas: true, repeatChannels: true, chunkSize: 1024 * 1024,
  });
  await writer.start({ profile: "", library: "swarm-gs export (@mcap/core)" });
  await writer.addMetadata({
    name: "swarm.trial",
    metadata: new Map([["trial_id", analysis.trial_id], ["log", analysis.log], ["clock", analysis.clock.shared ? "shared sim clock" : "recorder-aligned"]]),
  });

  const schemaIds = new Map();
  const channels = new Map();
  const sequences = new Map();
  const encoder = new TextEncoder();
  async function schemaId(name, encoding, data) {
    if (!schemaIds.has(name)) schemaIds.set(name, await writer.registerSchema({ name, encoding, data }));
    return schemaIds.get(name);
  }
  // The channel id of a topic (registered on first use), or undefined when filtered out.
  async function channel(topic, kind) {
    if (!keep(topic)) return undefined;
    if (!channels.has(topic)) {
      let id;
      if (kind.cdr) {
        const sid = await schemaId(kind.cdr, "omgidl", encoder.encode(idl.text));
        id = await writer.registerChannel({ topic, schemaId: sid, messageEncoding: "cdr", metadata: new Map() });
      } else {
        const sid = await schemaId(kind.json, "jsonschema", encoder.encode(JSON.stringify(jsonSchema(kind.json))));
        id = await writer.registerChannel({ topic, schemaId: sid, messageEncoding: "json", metadata: new Map() });
      }
      channels.set(topic, id);
      sequences.set(id, 0);
    }
    return channels.get(topic);
  }
  async function add(channelId, tau, publishNs, data) {
    if (channelId === undefined || !inWindow(tau)) return;
    const sequence = sequences.get(channelId);
    sequences.set(channelId, sequence + 1);
    const t = logTime(tau);
    await writer.addMessage({ channelId, sequence, logTime: t, publishTime: publishNs ?? t, data });
  }
  const addJson = (channelId, tau, publishNs, msg) =>
    channelId === undefined ? undefined : add(channelId, tau, publishNs, encoder.encode(JSON.stringify(msg)));

  const robots = new Map(analysis.robots.map((r) => [r.id, r]));
  const robotOfSubject = new Map(analysis.robots.map((r) => [r.subject, r]));
  const snapshots = analysis.coverage.grid.snapshot_t_s;
  const total = RECORDED_TOPICS.reduce((n, t) => n + count(t.table), 0) + analysis.coverage.series.length +
    snapshots.length + analysis.robots.reduce((n, r) => n + r.errors.length, 0);
  const progress = new Progress(total, opts.progress);

  // The arena, once at the start of the window.
  const t0 = fromNs ?? 0n;
  await addJson(await channel("/arena", { json: "foxglove.SceneUpdate" }), t0, undefined, arenaScene(analysis.arena, stamp(t0)));

  // Every recorded topic, row by row, plus the visualisation channels each row feeds.
  const tf = { json: "foxglove.FrameTransforms" };
  const pose = { json: "foxglove.PoseInFrame" };
  for (const t of RECORDED_TOPICS) {
    const cdr = new MessageWriter(t.type, idl.definitions);
    const raw = await channel(t.topic, { cdr: t.type });
    const stmt = db.prepare(selectSql(t));
    while (stmt.step()) {
      const row = stmt.getAsObject();
      const tau = clock.tau(t.table, row);
      const recv = BigInt(row.recv_ns_text ?? 0);
      if (raw !== undefined && inWindow(tau)) await add(raw, tau, recv, cdr.writeMessage(rowToMessage(idl, t, row)));
      const ts = stamp(logTime(tau));
      if (t.table === "mocap" && row.occluded === 0 && robotOfSubject.has(row.subject)) {
        const id = robotOfSubject.get(row.subject).id;
        const p = { position: { x: row.x_m, y: row.y_m, z: 0 }, orientation: { x: row.qx, y: row.qy, z: row.qz, w: row.qw } };
        await addJson(await channel(`/robots/${id}/truth`, pose), tau, recv, { timestamp: ts, frame_id: "arena", pose: p });
        await addJson(await channel("/tf", tf), tau, recv, {
          transforms: [{ timestamp: ts, parent_frame_id: "arena", child_frame_id: id, translation: p.position, rotation: p.orientation }],
        });
      } else if (t.table === "telemetry" && robots.get(row.robot_id)?.se2) {
        const a = alignPose(robots.get(row.robot_id).se2, row.x_m, row.y_m, row.yaw_rad);
        const p = { position: { x: a.x, y: a.y, z: 0 }, orientation: yawQuat(a.yaw) };
        await addJson(await channel(`/robots/${row.robot_id}/dead_reckoning`, pose), tau, recv, { timestamp: ts, frame_id: "arena", pose: p });
        await addJson(await channel("/tf", tf), tau, recv, {
          transforms: [{ timestamp: ts, parent_frame_id: "arena", child_frame_id: `${row.robot_id}/dead_reckoning`, translation: p.position, rotation: p.orientation }],
        });
      } else if (t.table === "events") {
        const text = [row.kind, row.obstacle_kind && `obstacle=${row.obstacle_kind}`, row.camera_class && `camera=${row.camera_class}`,
          row.detail].filter((s) => s).join(" ");
        await addJson(await channel("/events", { json: "foxglove.Log" }), tau, recv, {
          timestamp: ts, level: LOG_LEVEL[row.kind] ?? 2, message: text, name: row.robot_id, file: "", line: 0,
        });
      }
      progress.step();
    }
    stmt.free();
  }

  // The analysis's series.
  const coverageCh = await channel("/coverage", { json: "swarm.Coverage" });
  for (const [tS, c] of analysis.coverage.series) {
    await addJson(coverageCh, secToNs(tS), undefined, { coverage: c });
    progress.step();
  }
  for (const r of analysis.robots) {
    if (r.errors.length === 0) continue;  // not aligned (alignment status in analysis.json)
    const ch = await channel(`/robots/${r.id}/error`, { json: "swarm.PositionError" });
    for (const [tS, e] of r.errors) {
      await addJson(ch, secToNs(tS), undefined, { position_error_m: e });
      progress.step();
    }
  }
  const g = analysis.coverage.grid;
  const mapCh = await channel("/coverage/map", { json: "foxglove.Grid" });
  if (mapCh !== undefined) {
    const cells = fs.readFileSync(opts.grid);
    const size = g.cols * g.rows;
    if (cells.length !== size * snapshots.length) {
      throw new Error(`${opts.grid}: ${cells.length} bytes, expected ${snapshots.length} snapshots of ${g.cols} x ${g.rows}`);
    }
    for (let k = 0; k < snapshots.length; ++k) {
      const tau = secToNs(snapshots[k]);
      await addJson(mapCh, tau, undefined, {
        timestamp: stamp(logTime(tau)), frame_id: "arena",
        pose: { position: { x: g.x0_m, y: g.y0_m, z: 0 }, orientation: { x: 0, y: 0, z: 0, w: 1 } },
        column_count: g.cols, cell_size: { x: g.cell_m, y: g.cell_m }, row_stride: g.cols, cell_stride: 1,
        fields: [{ name: "coverage", offset: 0, type: 1 }],
        data: cells.subarray(k * size, (k + 1) * size).toString("base64"),
      });
      progress.step();
    }
  }
  progress.end();
  await writer.end();
  out.close();
  fs.renameSync(`${opts.out}.part`, opts.out);
  db.close();
  let messages = 0;
  for (const n of sequences.values()) messages += n;
  return { channels: channels.size, messages };
}

async function main() {
  const { values } = parseArgs({
    options: {
      db: { type: "string" }, analysis: { type: "string" }, grid: { type: "string" }, out: { type: "string" },
      idl: { type: "string" }, topics: { type: "string" }, "from-s": { type: "string" }, "to-s": { type: "string" },
      "no-progress": { type: "boolean" },
    },
  });
  for (const k of ["db", "analysis", "grid", "out"]) if (!values[k]) fail(`--${k} is required`);
  const seconds = (k) => {
    if (values[k] === undefined) return undefined;
    const v = Number(values[k]);
    if (!Number.isFinite(v) || v < 0) fail(`--${k} ${values[k]}: must be a number >= 0`);
    return v;
  };
  try {
    const r = await exportMcap({
      db: values.db, analysis: values.analysis, grid: values.grid, out: values.out, idl: values.idl,
      topics: values.topics, fromS: seconds("from-s"), toS: seconds("to-s"),
      progress: !values["no-progress"],
    });
    process.stdout.write(`wrote ${values.out}: ${r.channels} channels, ${r.messages} messages\n`);
  } catch (e) {
    fail(e.message);
  }
}

if (fileURLToPath(import.meta.url) === path.resolve(process.argv[1] ?? "")) await main();
