// The whole path a researcher runs, in a real browser: `percept study build --preview` of the
// chapter-10 study and of a chapter-11 study, `percept serve` of each, two participants who
// complete both in chromium (clicks to place items, as the pages allow without dragging),
// `percept export`, `percept analyze`; then the report's numbers (results.json and the numbers
// printed in report.html) must equal `percept stats` run directly on the rankings the
// participants gave.
import assert from "node:assert/strict";
import { execFileSync } from "node:child_process";
import { mkdtempSync, mkdirSync, readFileSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { percept, sourceDir, startServer, launch, exportResponses, cleanup, waitTask, realIds } from "./harness.mjs";

const run = (args) => JSON.parse(execFileSync(percept, [...args, "--json", "--quiet"], { encoding: "utf8" }));
const root = mkdtempSync(join(tmpdir(), "percept-whole-path-"));
const studies = [
  // The smallest previews that still go through every real step: 64 px textures; 64x48 video
  // at 2.5 frames per second (30 frames of the walkthrough per method).
  { config: "fractalization_study.json", scale: 0.125, dir: join(root, "fractalization") },
  { config: "region_methods_complex.json", scale: 0.1, dir: join(root, "complex") },
];

// Participant k's answer for a task, from the items sorted by id (so that both agree in part
// and the statistics are not degenerate). Columns: groups of at most three; rows: strict.
function plan(task, ids, k) {
  const sorted = [...ids].sort();
  if (task.type === "column_ranking") {
    const shapes = [[1, 2, 1, 3, 1, 2], [2, 1, 1, 1, 3, 2]];
    const order = k === 0 ? sorted : [sorted[1], sorted[0], ...sorted.slice(2, 7).reverse(), ...sorted.slice(7)];
    const groups = [];
    let i = 0;
    for (const size of shapes[k]) { groups.push(order.slice(i, i + size)); i += size; }
    return groups;
  }
  const order = k === 0 ? sorted : [sorted[2], sorted[0], sorted[1], sorted[5], sorted[3], sorted[4]];
  return order.map((id) => [id]);
}

async function participant(server, k, profile) {
  mkdirSync(profile, { recursive: true });
  const context = await launch(profile);
  const given = {};
  try {
    const page = await context.newPage();
    page.on("pageerror", (e) => { throw e; });
    await page.goto(server.url + `?PROLIFIC_PID=whole-path-${k}`);
    await page.click("#agree");
    await page.click("#start");
    for (;;) {
      await page.waitForSelector(".task, #completion-code", { timeout: 60000 });
      if (await page.locator("#completion-code").count()) break;
      const id = await page.getAttribute(".task", "data-task");
      if (await page.locator(".task-column_ranking").count()) {
        await waitTask(page, "column_ranking");
        const ids = await page.$$eval(".pool .pair", (n) => n.map((x) => x.dataset.id));
        const groups = plan({ type: "column_ranking" }, ids, k);
        for (const [c, group] of groups.entries())
          for (const item of group) {
            await page.click(`.pair[data-id="${item}"]`);
            await page.click(`.column[data-index="${c}"]`);
          }
        given[id] = groups;
      } else if (await page.locator(".task-row_ranking").count()) {
        await waitTask(page, "row_ranking");
        const ids = await page.$$eval(".row-top .stimulus", (n) => n.map((x) => x.dataset.id));
        const groups = plan({ type: "row_ranking" }, ids, k);
        for (const [s, [item]] of groups.entries()) {
          await page.click(`.stimulus[data-id="${item}"]`);
          await page.click(`.row-bottom .slot[data-index="${s}"]`);
        }
        given[id] = groups;
      } else if (await page.locator(".criteria").count()) {
        await page.locator(".criteria fieldset").first().locator('input[name="contrast"]').check();
      } else if (await page.locator(".questionnaire").count()) {
        for (const name of await page.$$eval('.questionnaire input[type="radio"]', (n) => [...new Set(n.map((x) => x.name))]))
          await page.locator(`input[name="${name}"]`).first().check();
      }
      await page.click("#continue");
      await page.waitForFunction((prev) => !document.querySelector(`.task[data-task="${prev}"]`), id, { timeout: 60000 });
    }
  } finally {
    await context.close();
  }
  return given;
}

// A ranking CSV (docs/formats.md) of one task from the export: header = the task's items, one row
// per participant, each cell the position of the item's group.
function rankingCsv(participants, task) {
  const trials = participants.map((p) => p.trials.find((t) => t.task === task));
  const items = trials[0].ranking.flat().sort();
  const rows = trials.map((t) => {
    const pos = {};
    t.ranking.forEach((g, i) => g.forEach((id) => { pos[id] = i + 1; }));
    return items.map((id) => pos[id]).join(",");
  });
  return { items, text: [items.join(","), ...rows].join("\n") + "\n" };
}

function close(a, b, tol, what) { assert.ok(Math.abs(a - b) <= tol, `${what}: ${a} vs ${b}`); }
// report.html prints numbers with %.{digits}g.
const g = (x, digits) => Number(Number(x).toPrecision(digits));

try {
  for (const s of studies) {
    const built = run(["study", "build", join(sourceDir, "stimuli_configs", s.config), "--preview", String(s.scale), "--out", join(s.dir, "study")]);
    assert.ok(built.items > 0 && built.built > 0, `${s.config}: something was built`);
    const again = run(["study", "build", join(sourceDir, "stimuli_configs", s.config), "--preview", String(s.scale), "--out", join(s.dir, "study")]);
    assert.equal(again.built, 0, `${s.config}: a second build is all current`);

    const server = await startServer(s.dir);
    let given;
    try {
      given = [await participant(server, 0, join(s.dir, "p0")), await participant(server, 1, join(s.dir, "p1"))];
    } finally {
      await server.stop();
    }
    const participants = exportResponses(server.db);
    assert.equal(participants.length, 2);
    const study = JSON.parse(readFileSync(join(s.dir, "study", "study.json"), "utf8"));
    const rankingTasks = study.tasks.filter((t) => t.type.endsWith("_ranking")).map((t) => t.id);
    const real = realIds(s.dir, server.db);
    participants.forEach((p, k) => {
      assert.equal(p.status, "completed");
      assert.equal(p.trials.length, Object.keys(given[k]).length);
      for (const t of p.trials) assert.deepEqual(t.ranking, real(given[k][t.task]), `${p.participant} ${t.task} is stored as given`);
    });
    if (s.config.startsWith("fractalization"))
      assert.notEqual(participants[0].assignment.condition, participants[1].assignment.condition, "both presentation orders");

    const responses = join(s.dir, "responses.jsonl");
    writeFileSync(responses, participants.map((p) => JSON.stringify(p)).join("\n") + "\n");
    const analyzeArgs = ["analyze", responses, "--manifest", join(s.dir, "study", "manifest.json"), "--out", join(s.dir, "report")];
    if (built.metrics_seconds > 0) analyzeArgs.push("--metrics", join(s.dir, "study", "metrics.csv"));
    execFileSync(percept, [...analyzeArgs, "--quiet"]);
    const results = JSON.parse(readFileSync(join(s.dir, "report", "results.json"), "utf8"));
    const html = readFileSync(join(s.dir, "report", "report.html"), "utf8");

    for (const task of rankingTasks) {
      const r = results.tasks.find((t) => t.task === task);
      assert.ok(r, `results.json has task ${task}`);
      const { items, text } = rankingCsv(participants, task);
      mkdirSync(join(s.dir, "csv"), { recursive: true });
      const csv = join(s.dir, "csv", `${task}.csv`);
      writeFileSync(csv, text);
      const w = run(["stats", "kendall-w", csv]);
      const th = run(["stats", "thurstone", csv, "--method", "thesis"]);
      const merged = r.kendall_w.merged;
      for (const key of ["W", "chi2", "p"]) close(merged[key], w[key], 1e-12 * Math.max(1, Math.abs(w[key])), `${task} ${key}`);
      assert.equal(merged.df, w.df);
      assert.deepEqual(r.items, items);
      th.items.forEach((id, i) => close(r.thesis.z[r.items.indexOf(id)], th.z[i], 1e-12, `${task} z(${id})`));

      // The same numbers as the report prints them.
      const section = html.split(`<small>(task ${task})</small></h2>`)[1].split("<h2>")[0];
      const row = section.match(/<tr><td>merged<\/td>((?:<td>[^<]*<\/td>)+)<\/tr>/);
      assert.ok(row, `${task}: the report has the merged concordance row`);
      const cells = [...row[1].matchAll(/<td>([^<]*)<\/td>/g)].map((m) => m[1]);
      assert.equal(Number(cells[0]), 2, `${task}: judges in the report`);
      assert.equal(Number(cells[1]), g(w.W, 3), `${task}: W in the report`);
      assert.equal(Number(cells[3]), g(w.chi2, 5), `${task}: chi2 in the report`);
      // The report prints a z within 1e-9 of the largest |z| of 0 (the mean-0 scale's rounding
      // noise on a middle item, 3.6e-16 in one run: html_scale_number).
      const extent = Math.max(...th.z.filter(Number.isFinite).map(Math.abs));
      th.items.forEach((id, i) => {
        const label = r.labels[r.items.indexOf(id)];
        const zrow = section.match(new RegExp(`<tr><td>${label}</td><td>[^<]*</td><td>[^<]*</td><td>([^<]*)</td>`));
        assert.ok(zrow, `${task}: the report lists ${label}`);
        const shown = Math.abs(th.z[i]) < 1e-9 * extent ? 0 : g(th.z[i], 4);
        if (Number.isFinite(th.z[i])) assert.equal(Number(zrow[1]), shown, `${task}: z(${id}) in the report`);
      });
    }
    console.log(`${s.config}: ${rankingTasks.length} ranking tasks, report = percept stats`);
  }
  console.log("whole path: ok");
} finally {
  cleanup(root);
}
