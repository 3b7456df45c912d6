// The researcher's dashboard: polls /api/admin/summary every few seconds. Every value from the
// server goes through textContent, so free text from participants can never become markup.
"use strict";
let secret = sessionStorage.getItem("percept-admin") || "";

function cell(row, value, numeric) {
  const td = document.createElement("td");
  td.textContent = value === null || value === undefined ? "–" : String(value);
  if (numeric) td.className = "num";
  row.appendChild(td);
  return td;
}
function table(headers, rows) {
  const tbl = document.createElement("table");
  const head = tbl.insertRow();
  for (const h of headers) { const th = document.createElement("th"); th.textContent = h; head.appendChild(th); }
  for (const r of rows) { const tr = tbl.insertRow(); for (const [v, num] of r) cell(tr, v, num); }
  return tbl;
}
const fmt = (x, d = 3) => (typeof x === "number" ? x.toFixed(d) : x);

async function download(kind) {
  const r = await fetch(`/api/admin/export.${kind}`, { headers: { Authorization: `Bearer ${secret}` } });
  if (!r.ok) return;
  const url = URL.createObjectURL(await r.blob());
  const a = document.createElement("a");
  a.href = url; a.download = `responses.${kind === "csv" ? "csv" : "jsonl"}`; a.click();
  URL.revokeObjectURL(url);
}

async function refresh() {
  const r = await fetch("/api/admin/summary", { headers: { Authorization: `Bearer ${secret}` }, cache: "no-store" });
  if (r.status === 401) { sessionStorage.removeItem("percept-admin"); document.getElementById("login").hidden = false; document.getElementById("error").textContent = "Wrong secret."; return false; }
  const s = await r.json();
  document.getElementById("login").hidden = true;
  document.getElementById("dashboard").hidden = false;
  document.getElementById("error").textContent = "";
  document.getElementById("conditions").replaceChildren(table(["condition", "active", "completed", "abandoned"],
    Object.entries(s.conditions).map(([c, n]) => [[c], [n.active, 1], [n.completed, 1], [n.abandoned, 1]])));
  const tasks = document.getElementById("tasks");
  // Two panels per task: live (active and completed participants) and completed (completed, no
  // failed catch trial), the set `percept analyze` counts by default: its W equals the report's.
  const done = (t) => (t.completed && t.completed.W !== undefined ? t.completed : null);
  tasks.replaceChildren(table(["task", "type", "answers", "mean duration (s)", "W, live: active + completed", "χ²", "p", "judges",
    "W, completed (as the report)", "judges"],
    s.tasks.map((t) => [[t.task], [t.type], [t.answers, 1], [t.mean_client_ms !== undefined ? fmt(t.mean_client_ms / 1000, 1) : null, 1],
      [t.kendall_w ? fmt(t.kendall_w.W) : null, 1], [t.kendall_w ? fmt(t.kendall_w.chi2, 2) : null, 1],
      [t.kendall_w ? (t.kendall_w.p === null ? null : t.kendall_w.p.toExponential(2)) : null, 1], [t.kendall_w ? t.kendall_w.m : null, 1],
      [done(t) ? fmt(done(t).W) : null, 1], [t.completed ? t.completed.m : null, 1]])));
  const note = document.createElement("p");
  note.textContent = "Live: active and completed participants (abandoned ones and practice trials left out). " +
    "Completed: completed participants without a failed attention (catch) trial, the participants percept analyze counts by default" +
    (s.completed_failed_catch ? ` (${s.completed_failed_catch} completed participant(s) left out for a failed catch trial).` : ".");
  tasks.appendChild(note);
  // A page report that failed its check was left out of the answer (docs/formats.md): a bug of
  // the page, worth knowing while the study runs.
  const faulty = s.tasks.filter((t) => t.report_errors > 0);
  if (faulty.length) {
    const warn = document.createElement("p");
    warn.className = "report-errors";
    warn.setAttribute("role", "status");
    const n = faulty.reduce((sum, t) => sum + t.report_errors, 0);
    warn.textContent = `Check the participant page: ${n} answer${n === 1 ? "" : "s"} (` +
      faulty.map((t) => `${t.task}: ${t.report_errors}`).join(", ") +
      ") came with a page report (display, playback or events) that failed its check. The report was left out " +
      "and the answer stored; the reasons are in the export's report_errors.";
    tasks.appendChild(warn);
  }
  for (const t of s.tasks) {
    if (!t.z_scores) continue;
    const h = document.createElement("h3");
    const first = t.direction && t.direction.first ? ` (${t.direction.first})` : "";
    h.textContent = `z-scores: ${t.task} (${t.criterion}), live; positive z = ranked first${first}`;
    const sorted = t.z_scores.slice().sort((a, b) => (b.z ?? 0) - (a.z ?? 0));
    const rows = sorted.map((z) => [[z.item], [fmt(z.mean_rank, 2), 1], [fmt(z.z), 1]]);
    const tbl = table(["item", "mean rank", "z"], rows);
    sorted.forEach((z, i) => {
      const bar = document.createElement("span");
      bar.className = "zbar" + (z.z < 0 ? " neg" : "");
      bar.style.width = `${Math.min(Math.abs(z.z ?? 0) * 40, 160)}px`;
      tbl.rows[i + 1].appendChild(document.createElement("td")).appendChild(bar);
    });
    tasks.append(h, tbl);
    if (t.warning) { const p = document.createElement("p"); p.textContent = t.warning; tasks.appendChild(p); }
  }
  const people = table(["participant", "status", "condition", "language", "started", "finished", "progress", "durations (s)", ""],
    s.participants.map((p) => [[p.participant], [p.status], [p.condition], [p.language], [p.started_at], [p.finished_at || null], [`${p.answered}/${p.tasks}`, 1],
      [p.durations.map((d) => `${d.task}: ${(d.client_ms / 1000).toFixed(1)}`).join(", ")], [""]]));
  s.participants.forEach((p, i) => {
    if (p.status === "completed") return;
    const next = p.status === "abandoned" ? "active" : "abandoned";
    const b = document.createElement("button");
    b.textContent = next === "abandoned" ? "mark abandoned" : "reactivate";
    b.addEventListener("click", async () => {
      await fetch(`/api/admin/participants/${encodeURIComponent(p.participant)}/status`, { method: "POST", headers: { Authorization: `Bearer ${secret}`, "Content-Type": "application/json" }, body: JSON.stringify({ status: next }) });
      refresh();
    });
    people.rows[i + 1].cells[8].appendChild(b);
  });
  document.getElementById("participants").replaceChildren(people);
  document.getElementById("updated").textContent = `updated ${new Date().toLocaleTimeString()}`;
  return true;
}

document.getElementById("login").addEventListener("submit", async (e) => {
  e.preventDefault();
  secret = document.getElementById("secret").value.trim();
  if (await refresh()) sessionStorage.setItem("percept-admin", secret);
});
document.getElementById("export-json").addEventListener("click", (e) => { e.preventDefault(); download("json"); });
document.getElementById("export-csv").addEventListener("click", (e) => { e.preventDefault(); download("csv"); });
if (secret) refresh();
setInterval(() => { if (secret && !document.getElementById("dashboard").hidden) refresh(); }, 5000);
