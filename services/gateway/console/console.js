// The rhtamp console: sign in with an API key (kept in sessionStorage, this tab only),
// submit problems, list the key's runs, follow one run live. It calls the same REST API
// as every other client; text from the server is always set as text, never as HTML.
"use strict";

const KEY = "rhtamp.apiKey";
const SPLIT = [
  ["task_planning_s", "task planning", "#4c72b0"],
  ["reasoning_s", "reasoning", "#dd8452"],
  ["motion_planning_s", "motion planning", "#55a868"],
  ["execution_s", "execution (robot)", "#8172b3"],
];
const FINAL = new Set(["succeeded", "failed", "cancelled"]);
const $ = (id) => document.getElementById(id);
let follow = null; // the run page's AbortController

function apiKey() { return sessionStorage.getItem(KEY); }

async function api(path, options = {}) {
  const headers = Object.assign({ Authorization: `Bearer ${apiKey()}` }, options.headers || {});
  const res = await fetch(path, Object.assign({}, options, { headers }));
  if (res.status === 401) { signOut(); throw new Error("the API key was refused"); }
  if (!res.ok) {
    let detail = `${res.status}`;
    try {
      const body = await res.json();
      const first = Array.isArray(body.detail) ? body.detail[0] : null;
      detail = first ? `${(first.loc || []).join(".")}: ${first.msg}` : String(body.detail || detail);
    } catch (e) { /* not JSON */ }
    throw new Error(detail);
  }
  return res;
}

function show(page) {
  for (const s of document.querySelectorAll(".page")) s.hidden = s.id !== page;
}

function text(el, value) { el.textContent = value == null ? "" : String(value); }

function signOut() {
  sessionStorage.removeItem(KEY);
  location.hash = "#/sign-in";
  route();
}

async function signIn(ev) {
  ev.preventDefault();
  sessionStorage.setItem(KEY, $("api-key").value.trim());
  try {
    await api("/v1/runs?limit=1");
    $("api-key").value = "";
    text($("sign-in-error"), "");
    location.hash = "#/runs";
  } catch (e) {
    sessionStorage.removeItem(KEY);
    text($("sign-in-error"), `Not signed in: ${e.message}`);
  }
}

// ------------------------------------------------------------------ submit

async function loadScenarios() {
  const select = $("scenario");
  if (select.options.length) return;
  const body = await (await api("/v1/scenarios")).json();
  for (const name of body.scenarios) {
    const opt = document.createElement("option");
    opt.value = name; opt.textContent = name;
    select.appendChild(opt);
  }
}

function numberOrNull(id) {
  const raw = $(id).value.trim();
  return raw === "" ? null : Number(raw);
}

async function submit(ev) {
  ev.preventDefault();
  text($("submit-error"), "");
  const body = {};
  const file = $("scene-file").files[0];
  try {
    if (file) {
      // YAML or JSON, read and checked by the gateway (the field errors name the line's key).
      const parsed = await api("/v1/scenes/parse", {
        method: "POST", body: await file.text(), headers: { "Content-Type": "application/yaml" },
      });
      body.scene = await parsed.json();
    } else {
      body.scenario = $("scenario").value;
    }
  } catch (e) {
    text($("submit-error"), `Scene file not accepted: ${e.message}`);
    return;
  }
  if ($("robot").value) body.robot = $("robot").value;
  const h = $("horizon").value.trim();
  body.horizon = h === "inf" ? "inf" : Number.parseInt(h, 10);
  body.baseline = $("baseline").checked;
  body.seed = Number.parseInt($("seed").value || "0", 10);
  body.realtime = $("realtime").checked;
  for (const [id, field] of [["move-prob", "move_prob"], ["grasp-fail-prob", "grasp_fail_prob"],
                             ["perception-noise", "perception_noise"]]) {
    const v = numberOrNull(id);
    if (v !== null) body[field] = v;
  }
  try {
    const res = await api("/v1/runs", {
      method: "POST", body: JSON.stringify(body), headers: { "Content-Type": "application/json" },
    });
    const rec = await res.json();
    location.hash = `#/run/${rec.id}`;
  } catch (e) {
    text($("submit-error"), `Not submitted: ${e.message}`);
  }
}

// ------------------------------------------------------------------ runs

function problemOf(rec) {
  return rec.request.scenario || (rec.request.scene && rec.request.scene.name) || "inline scene";
}

async function listRuns() {
  const runs = await (await api("/v1/runs?limit=200")).json();
  const rows = $("run-rows");
  rows.replaceChildren();
  for (const rec of runs) {
    const tr = document.createElement("tr");
    const link = document.createElement("a");
    link.href = `#/run/${encodeURIComponent(rec.id)}`;
    text(link, rec.id);
    const cells = [link, problemOf(rec), rec.request.robot || "scene's", String(rec.request.horizon),
                   rec.status, new Date(rec.created_at * 1000).toLocaleString()];
    for (const c of cells) {
      const td = document.createElement("td");
      if (c instanceof Node) td.appendChild(c); else text(td, c);
      tr.appendChild(td);
    }
    tr.dataset.status = rec.status;
    rows.appendChild(tr);
  }
}

// ------------------------------------------------------------------ one run

function drawSplit(spent) {
  const total = SPLIT.reduce((t, [k]) => t + (spent[k] || 0), 0);
  const bar = $("split-bar");
  const legend = $("split-legend");
  bar.replaceChildren(); legend.replaceChildren();
  for (const [k, label, colour] of SPLIT) {
    const v = spent[k] || 0;
    const part = document.createElement("span");
    part.style.width = total > 0 ? `${(100 * v) / total}%` : "0";
    part.style.background = colour;
    part.title = `${label}: ${v.toFixed(1)} s`;
    bar.appendChild(part);
    const li = document.createElement("li");
    const swatch = document.createElement("i");
    swatch.style.background = colour;
    li.appendChild(swatch);
    li.appendChild(document.createTextNode(`${label} ${v.toFixed(1)} s`));
    legend.appendChild(li);
  }
}

function onEvent(ev) {
  const li = document.createElement("li");
  li.className = `event ${ev.kind}`;
  text(li, `[${ev.iteration}] ${ev.kind}: ${ev.message}`);
  $("events").prepend(li);
  text($("run-iteration"), ev.iteration);
  const d = ev.data || {};
  if (d.spent) drawSplit(d.spent);
  if (ev.kind === "horizon_check" && Array.isArray(d.window)) text($("run-window"), d.window.join(", "));
  if (ev.kind === "execution" && d.action) text($("run-action"), d.action);
  if (ev.kind === "replan" && Array.isArray(d.added) && d.added.length) {
    text($("run-learned"), d.added.join(", "));
  }
  if (ev.kind !== "run_finished" && $("run-status").dataset.status === "queued") setStatus("running");
  if (ev.kind === "run_finished") {
    const status = (d.result && d.result.status) || "failed";
    setStatus(status);
  }
}

function setStatus(status) {
  const el = $("run-status");
  text(el, status);
  el.dataset.status = status;
  $("replay-button").disabled = !FINAL.has(status);
}

// Server-Sent Events over fetch (EventSource cannot send the API key), resumed with
// Last-Event-ID after a dropped connection.
async function streamEvents(runId, signal) {
  let last = 0;
  for (let attempt = 0; attempt < 1000 && !signal.aborted; attempt++) {
    try {
      const headers = last ? { "Last-Event-ID": String(last) } : {};
      const res = await api(`/v1/runs/${encodeURIComponent(runId)}/events`, { headers, signal });
      const reader = res.body.getReader();
      const decoder = new TextDecoder();
      let buffer = "";
      for (;;) {
        const { value, done } = await reader.read();
        if (done) break;
        buffer += decoder.decode(value, { stream: true });
        let cut;
        while ((cut = buffer.indexOf("\n\n")) >= 0) {
          const block = buffer.slice(0, cut); buffer = buffer.slice(cut + 2);
          const data = block.split("\n").filter((l) => l.startsWith("data: ")).map((l) => l.slice(6)).join("\n");
          if (!data) continue;
          const ev = JSON.parse(data);
          last = ev.seq;
          onEvent(ev);
          if (ev.kind === "run_finished") return;
        }
      }
      const rec = await (await api(`/v1/runs/${encodeURIComponent(runId)}`)).json();
      if (FINAL.has(rec.status)) { setStatus(rec.status); return; }
    } catch (e) {
      if (signal.aborted) return;
    }
    await new Promise((r) => setTimeout(r, 1000));
  }
}

async function downloadReplay(runId) {
  text($("replay-note"), "making the replay...");
  try {
    const res = await api(`/v1/runs/${encodeURIComponent(runId)}/replay`);
    const url = URL.createObjectURL(await res.blob());
    const a = document.createElement("a");
    a.href = url; a.download = `rhtamp-run-${runId}.html`;
    document.body.appendChild(a); a.click(); a.remove();
    setTimeout(() => URL.revokeObjectURL(url), 60000);
    text($("replay-note"), "");
  } catch (e) {
    text($("replay-note"), `No replay: ${e.message}`);
  }
}

async function openRun(runId) {
  if (follow) follow.abort();
  follow = new AbortController();
  text($("run-id"), runId);
  for (const id of ["run-iteration", "run-window", "run-action", "run-learned"]) text($(id), "-");
  $("events").replaceChildren();
  drawSplit({});
  const rec = await (await api(`/v1/runs/${encodeURIComponent(runId)}`)).json();
  text($("run-problem"), `${problemOf(rec)}, robot ${rec.request.robot || "of the scene"}, h = ${rec.request.horizon}${rec.request.baseline ? ", baseline" : ""}, seed ${rec.request.seed}`);
  setStatus(rec.status);
  $("replay-button").onclick = () => downloadReplay(runId);
  try {
    const link = await (await api(`/v1/runs/${encodeURIComponent(runId)}/view`)).json();
    const origin = document.body.dataset.viewerOrigin;
    if (origin && link.url.startsWith(origin)) $("viewer").src = link.url;
  } catch (e) {
    text($("replay-note"), `No live view: ${e.message}`);
  }
  streamEvents(runId, follow.signal);
}

// ------------------------------------------------------------------ routing

async function route() {
  const hash = location.hash || "#/runs";
  const signed = Boolean(apiKey());
  $("sign-out").hidden = !signed;
  if (!signed) { show("sign-in"); return; }
  if (follow && !hash.startsWith("#/run/")) { follow.abort(); follow = null; $("viewer").src = "about:blank"; }
  try {
    if (hash === "#/submit") { show("submit"); await loadScenarios(); }
    else if (hash.startsWith("#/run/")) { show("run"); await openRun(decodeURIComponent(hash.slice(6))); }
    else { show("runs"); await listRuns(); }
  } catch (e) {
    show("runs");
    text($("run-rows"), `Could not load: ${e.message}`);
  }
}

window.addEventListener("hashchange", route);
document.addEventListener("DOMContentLoaded", () => {
  $("sign-in-form").addEventListener("submit", signIn);
  $("submit-form").addEventListener("submit", submit);
  $("sign-out").addEventListener("click", signOut);
  route();
  setInterval(() => { if (!$("runs").hidden) listRuns().catch(() => {}); }, 3000);
});
