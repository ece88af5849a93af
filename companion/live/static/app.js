// OverFOMO live view: follows /updates (server-sent events) and draws the flight with SVG and canvas.
"use strict";

const state = { layers: {}, frames: [], events: [], ended: false };
const $ = (id) => document.getElementById(id);
const SVG_NS = "http://www.w3.org/2000/svg";
const WARNING_WORDS = ["fallback", "error", "lost", "rtl", "fail", "refused", "restarted", "ended", "gone"];

// --- geometry: a local east/north frame in metres around the field -------------------------------------------

let origin = null; // [lat, lon]
function originFor() {
  const ring = state.layers.outline && state.layers.outline[0];
  if (ring && ring.length) return [ring[0][1], ring[0][0]];
  const path = state.layers.path || [];
  if (path.length) return path[0];
  const located = state.frames.find((f) => f.lat != null && f.lon != null);
  return located ? [located.lat, located.lon] : null;
}
function toLocal(lat, lon) {
  const east = (lon - origin[1]) * 111320 * Math.cos((origin[0] * Math.PI) / 180);
  const north = (lat - origin[0]) * 110574;
  return [east, north];
}
function bounds() {
  const points = [];
  for (const ring of state.layers.outline || []) for (const [lon, lat] of ring) points.push(toLocal(lat, lon));
  for (const [lat, lon] of state.layers.path || []) points.push(toLocal(lat, lon));
  if (!points.length) for (const f of state.frames) if (f.lat != null) points.push(toLocal(f.lat, f.lon));
  if (!points.length) return null;
  const xs = points.map((p) => p[0]), ys = points.map((p) => p[1]);
  const margin = 4;
  return { x0: Math.min(...xs) - margin, x1: Math.max(...xs) + margin, y0: Math.min(...ys) - margin, y1: Math.max(...ys) + margin };
}

// --- speed colours --------------------------------------------------------------------------------------------

function speedRange() {
  const law = state.layers.law || {};
  if (law.nominal != null && law.q != null && law.q > 0) return [law.nominal - law.q, law.nominal + law.q];
  const cmds = state.frames.map((f) => f.speed_cmd).filter((v) => v != null);
  if (!cmds.length) return [0, 1];
  const lo = Math.min(...cmds), hi = Math.max(...cmds);
  return hi > lo ? [lo, hi] : [lo - 0.5, hi + 0.5];
}
function speedColour(v) {
  if (v == null) return "#999";
  const [lo, hi] = speedRange();
  const x = Math.max(0, Math.min(1, (v - lo) / (hi - lo)));
  return `hsl(${Math.round(230 - 230 * x)}, 75%, 45%)`; // slow: blue, fast: red
}

// --- the map ----------------------------------------------------------------------------------------------------

let drawnTrack = 0;
function drawLayers() {
  origin = originFor();
  const box = origin && bounds();
  const map = $("map");
  if (!box) { $("map-note").textContent = "waiting for the flight's position"; return false; }
  map.setAttribute("viewBox", `${box.x0} ${-box.y1} ${box.x1 - box.x0} ${box.y1 - box.y0}`);
  const outline = $("outline");
  outline.replaceChildren();
  if (state.layers.outline) {
    const d = state.layers.outline.map((ring) => "M" + ring.map(([lon, lat]) => {
      const [x, y] = toLocal(lat, lon); return `${x.toFixed(2)},${(-y).toFixed(2)}`;
    }).join("L") + "Z").join(" ");
    const path = document.createElementNS(SVG_NS, "path");
    path.setAttribute("d", d);
    outline.appendChild(path);
  }
  $("planned").setAttribute("points", (state.layers.path || []).map(([lat, lon]) => {
    const [x, y] = toLocal(lat, lon); return `${x.toFixed(2)},${(-y).toFixed(2)}`;
  }).join(" "));
  const notes = [];
  if (!state.layers.outline) notes.push(state.layers.field ? `the field outline (${state.layers.field}) cannot be read from here` : "this flight flew a mission file: no field outline");
  const [lo, hi] = speedRange();
  $("speed-legend").innerHTML = `track colour: commanded speed <span style="color:${speedColour(lo)}">&#9632; ${lo.toFixed(1)}</span> &ndash; <span style="color:${speedColour(hi)}">&#9632; ${hi.toFixed(1)} m/s</span>`;
  $("map-note").textContent = notes.join("; ");
  $("track").replaceChildren();
  drawnTrack = 0;
  return true;
}
let lastLocated = null;
function drawTrack() {
  const track = $("track");
  for (; drawnTrack < state.frames.length; drawnTrack++) {
    const f = state.frames[drawnTrack];
    if (f.lat == null || f.lon == null) continue;
    const here = toLocal(f.lat, f.lon);
    if (lastLocated) {
      const line = document.createElementNS(SVG_NS, "line");
      line.setAttribute("x1", lastLocated[0].toFixed(2)); line.setAttribute("y1", (-lastLocated[1]).toFixed(2));
      line.setAttribute("x2", here[0].toFixed(2)); line.setAttribute("y2", (-here[1]).toFixed(2));
      line.setAttribute("stroke", speedColour(f.speed_cmd));
      track.appendChild(line);
    }
    lastLocated = here;
    track.dataset.points = String(Number(track.dataset.points || 0) + 1);
  }
  const vehicle = $("vehicle");
  if (lastLocated) {
    vehicle.setAttribute("cx", lastLocated[0]); vehicle.setAttribute("cy", -lastLocated[1]);
    const box = bounds(); vehicle.setAttribute("r", box ? Math.max(0.3, (box.x1 - box.x0) / 80) : 0.5);
  }
}

// --- the newest frame -----------------------------------------------------------------------------------------

const fmt = (v, digits) => (v == null ? "–" : Number(v).toFixed(digits));
function setBar(id, value, max) {
  $(id).style.width = value == null ? "0" : `${Math.max(0, Math.min(1, value / max)) * 100}%`;
  $(id + "-value").textContent = fmt(value, 4);
}
let shownImage = null, shownOverlay = null;
function drawNewest() {
  $("frame-count").textContent = String(state.frames.length);
  const f = state.frames[state.frames.length - 1];
  if (!f) return;
  $("latest-seq").textContent = String(f.seq);
  $("latest-cr").textContent = fmt(f.cr, 4);
  $("latest-cl").textContent = fmt(f.cl, 4);
  $("latest-g").textContent = fmt(f.G, 3);
  $("latest-cmd").textContent = f.speed_cmd == null ? "–" : `${fmt(f.speed_cmd, 2)} m/s`;
  $("latest-speed").textContent = f.speed == null ? "–" : `${fmt(f.speed, 2)} m/s`;
  $("latest-mode").textContent = f.mode || "–";
  $("frame-caption").textContent = `seq ${f.seq}` + (f.t == null ? "" : `, t = ${fmt(f.t, 1)} s`) + (f.fallback ? ` (${f.fallback})` : "");
  setBar("bar-cr", f.cr, 1); setBar("bar-cl", f.cl, 1); setBar("bar-g", f.G, 1);
  const newestWithImage = [...state.frames].reverse().find((fr) => fr.image);
  if (newestWithImage && newestWithImage.seq !== shownImage) {
    shownImage = newestWithImage.seq;
    $("frame-img").src = `frame/${newestWithImage.seq}`;
  }
  // The model's class map over the newest frame that has one (the same frame as the camera's where it has).
  const newestWithClasses = [...state.frames].reverse().find((fr) => fr.image && fr.classes);
  if (newestWithClasses && newestWithClasses.seq !== shownOverlay) {
    shownOverlay = newestWithClasses.seq;
    const img = $("overlay-img");
    img.hidden = false;
    $("overlay-bars").hidden = true;
    img.dataset.seq = String(newestWithClasses.seq);
    img.src = `overlay/${newestWithClasses.seq}`;
    $("overlay-seq").textContent = `(seq ${newestWithClasses.seq}, cr ${fmt(newestWithClasses.cr, 4)})`;
  }
}

// --- plots ------------------------------------------------------------------------------------------------------

function plot(canvas, series, yMin, yMax, unit) {
  const ctx = canvas.getContext("2d"), w = canvas.width, h = canvas.height, left = 40, right = 8, top = 16, bottom = 18;
  ctx.clearRect(0, 0, w, h);
  const frames = state.frames.filter((f) => f.t != null);
  ctx.font = "11px sans-serif"; ctx.fillStyle = "#5f6b64"; ctx.strokeStyle = "#d5dad6";
  ctx.strokeRect(left, top, w - left - right, h - top - bottom);
  let lo = yMin, hi = yMax;
  for (const s of series) for (const f of frames) if (f[s.key] != null) { lo = Math.min(lo, f[s.key]); hi = Math.max(hi, f[s.key]); }
  if (hi <= lo) hi = lo + 1;
  ctx.fillText(`${hi.toFixed(1)}${unit}`, 2, top + 8); ctx.fillText(`${lo.toFixed(1)}${unit}`, 2, h - bottom);
  let x = left + 4;
  for (const s of series) { ctx.fillStyle = s.colour; ctx.fillText(s.label, x, 11); x += ctx.measureText(s.label).width + 14; }
  if (frames.length < 1) return;
  const t0 = frames[0].t, t1 = Math.max(frames[frames.length - 1].t, t0 + 1);
  ctx.fillStyle = "#5f6b64"; ctx.fillText(`t ${t0.toFixed(0)} … ${t1.toFixed(0)} s`, w - 110, h - 4);
  const px = (t) => left + ((t - t0) / (t1 - t0)) * (w - left - right);
  const py = (v) => top + (1 - (v - lo) / (hi - lo)) * (h - top - bottom);
  for (const s of series) {
    ctx.strokeStyle = s.colour; ctx.lineWidth = 1.5; ctx.beginPath();
    let pen = false;
    for (const f of frames) {
      const v = f[s.key];
      if (v == null) { pen = false; continue; }
      if (pen) ctx.lineTo(px(f.t), py(v)); else ctx.moveTo(px(f.t), py(v));
      pen = true;
    }
    ctx.stroke();
  }
}
function drawPlots() {
  plot($("plot-metrics"), [{ key: "cr", label: "cr", colour: "#2f7d4a" }, { key: "cl", label: "cl", colour: "#888" }], 0, 1, "");
  plot($("plot-g"), [{ key: "G", label: "G", colour: "#7a3fa0" }], 0, 1, "");
  plot($("plot-speed"), [{ key: "speed_cmd", label: "commanded speed", colour: "#d0651b" },
    { key: "speed", label: "measured speed", colour: "#2460a7" }], 0, 1, " m/s");
}

// --- mosaic: each frame's image, small, where its footprint lies --------------------------------------------

const mosaic = { drawn: new Set(), loading: false, box: null };
function resetMosaic() {
  mosaic.drawn = new Set(); mosaic.box = origin ? bounds() : null;
  const canvas = $("mosaic"); canvas.getContext("2d").clearRect(0, 0, canvas.width, canvas.height);
}
function drawFootprint(f, image) {
  if (!mosaic.box || f.lat == null) return;
  const canvas = $("mosaic"), ctx = canvas.getContext("2d"), box = mosaic.box;
  const scale = Math.min(canvas.width / (box.x1 - box.x0), canvas.height / (box.y1 - box.y0));
  const camera = state.layers.camera || {};
  const alt = f.alt != null && f.alt > 0.5 ? f.alt : camera.altitude_m || 10;
  const widthM = 2 * alt * Math.tan(((camera.hfov_deg || 60) * Math.PI) / 360);
  const heightM = widthM * (image.naturalHeight / image.naturalWidth);
  const [x, y] = toLocal(f.lat, f.lon);
  ctx.save();
  ctx.translate((x - box.x0) * scale, (box.y1 - y) * scale);
  ctx.rotate(((f.yaw || 0) * Math.PI) / 180); // the image's top points along the heading
  ctx.drawImage(image, (-widthM / 2) * scale, (-heightM / 2) * scale, widthM * scale, heightM * scale);
  ctx.restore();
  mosaic.drawn.add(f.seq);
  $("mosaic-count").textContent = `${mosaic.drawn.size} frames`;
}
function loadNextMosaicFrame() {
  if (mosaic.loading || !mosaic.box) return;
  const f = state.frames.find((fr) => fr.image && fr.lat != null && !mosaic.drawn.has(fr.seq));
  if (!f) return;
  mosaic.loading = true;
  const image = new Image();
  image.onload = () => { drawFootprint(f, image); mosaic.loading = false; loadNextMosaicFrame(); };
  image.onerror = () => { mosaic.drawn.add(f.seq); mosaic.loading = false; loadNextMosaicFrame(); };
  image.src = `frame/${f.seq}`;
}

// --- events -----------------------------------------------------------------------------------------------------

let drawnEvents = 0;
function drawEvents() {
  const list = $("events");
  for (; drawnEvents < state.events.length; drawnEvents++) {
    const e = state.events[drawnEvents];
    const item = document.createElement("li");
    if (WARNING_WORDS.some((w) => (e.kind || "").includes(w))) item.className = "warn";
    const kind = document.createElement("span"); kind.className = "kind"; kind.textContent = e.kind || "";
    const when = e.t == null ? "" : `t ${Number(e.t).toFixed(1)} s: `;
    item.append(kind, document.createTextNode(when + (e.message || "")));
    list.prepend(item);
  }
}

// --- rendering and the stream ------------------------------------------------------------------------------

let renderPending = false, fullRedraw = true;
function render() {
  renderPending = false;
  if (fullRedraw || !origin) {
    if (drawLayers()) { fullRedraw = false; lastLocated = null; $("track").dataset.points = "0"; resetMosaic(); }
  }
  if (origin) drawTrack();
  drawNewest();
  drawPlots();
  drawEvents();
  loadNextMosaicFrame();
  setStatus();
}
function scheduleRender(full) {
  if (full) fullRedraw = true;
  if (!renderPending) { renderPending = true; setTimeout(render, 30); }
}
let connected = false;
function setStatus() {
  const status = $("status");
  const text = state.ended ? "flight ended" : connected ? "live" : "reconnecting";
  status.textContent = text;
  status.className = "status " + (state.ended ? "ended" : connected ? "live" : "reconnecting");
}
function connect() {
  const source = new EventSource("updates");
  source.onopen = () => { connected = true; setStatus(); };
  source.onerror = () => { connected = false; setStatus(); };
  source.addEventListener("snapshot", (e) => {
    const snap = JSON.parse(e.data);
    state.layers = snap.layers || {}; state.frames = snap.frames || []; state.events = snap.events || [];
    state.ended = !!snap.ended;
    drawnEvents = 0; $("events").replaceChildren();
    scheduleRender(true);
  });
  source.addEventListener("layers", (e) => { state.layers = JSON.parse(e.data); scheduleRender(true); });
  source.addEventListener("frame", (e) => { state.frames.push(JSON.parse(e.data)); scheduleRender(false); });
  source.addEventListener("event", (e) => {
    const event = JSON.parse(e.data);
    state.events.push(event);
    if (event.kind === "end") state.ended = true;
    scheduleRender(false);
  });
}
connect();
