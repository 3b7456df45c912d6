// Chapter 10 in a real browser: two sets ranked into columns by mouse drags (with ties and a
// refused fourth pair in a full column), a reload in the middle of the second set, the criteria
// form (with markup in its free text), the questionnaire, the completion code; then the
// database holds exactly these answers, in order, with durations.
import assert from "node:assert/strict";
import { makeStudy, startServer, launch, drag, exportResponses, cleanup, waitTask, realIds } from "./harness.mjs";

const dir = makeStudy("columns");
const server = await startServer(dir);
const context = await launch(dir);
try {
  const page = await context.newPage();
  page.on("pageerror", (e) => { throw e; });
  page.on("console", (m) => { if (m.type() === "warning" || m.type() === "error") console.log("browser:", m.text()); });
  await page.goto(server.url + "?PROLIFIC_PID=pid-42&STUDY_ID=st-1&lang=en");
  await page.click("#agree");
  await page.click("#start");

  const expected = [];
  // Column c gets the pairs listed; columns left empty are skipped in the ranking.
  const plan = [[0, 1, 2], [3], [], [4, 5], [6], [7, 8, 9]];
  async function rankSet(reloadAfter) {
    await waitTask(page, "column_ranking");
    const task = await page.getAttribute(".task", "data-task");
    const ids = await page.$$eval(".pool .pair", (n) => n.map((x) => x.dataset.id));
    assert.equal(ids.length, 10);
    let moved = 0;
    for (const [c, members] of plan.entries()) {
      for (const m of members) {
        if (reloadAfter !== undefined && moved === reloadAfter) {
          await page.reload();
          await waitTask(page, "column_ranking");
          assert.equal(await page.getAttribute(".task", "data-task"), task, "the reload resumes the same task");
          assert.equal(await page.locator(".pool .pair").count(), 10 - moved, "the arrangement is restored");
          reloadAfter = undefined;
        }
        await drag(page, page.locator(`.pair[data-id="${ids[m]}"]`), page.locator(`.column[data-index="${c}"]`));
        moved++;
        assert.equal(await page.locator(`.column[data-index="${c}"] .pair[data-id="${ids[m]}"]`).count(), 1, `pair placed in column ${c}`);
      }
    }
    // A fourth pair in a full column is refused: take one back to the pool, try, put it back.
    await drag(page, page.locator(`.pair[data-id="${ids[9]}"]`), page.locator(".pool"));
    assert.equal(await page.locator("#continue").isDisabled(), true, "Continue waits for an empty pool");
    await drag(page, page.locator(`.pair[data-id="${ids[9]}"]`), page.locator('.column[data-index="0"]'));
    assert.equal(await page.locator('.column[data-index="0"] .pair').count(), 3, "at most three per column");
    await drag(page, page.locator(`.pair[data-id="${ids[9]}"]`), page.locator('.column[data-index="5"]'));
    // The close-up shows both images at native size.
    await page.hover(`.pair[data-id="${ids[4]}"]`);
    await page.waitForFunction(() => [...document.querySelectorAll(".closeup img")].every((i) => i.complete && i.naturalWidth > 0 && Math.abs(i.getBoundingClientRect().width - i.naturalWidth / devicePixelRatio) < 0.5));
    expected.push({ task, ranking: plan.filter((g) => g.length).map((g) => g.map((m) => ids[m])) });
    await page.click("#continue");
  }
  await rankSet();
  await rankSet(5);

  await page.waitForSelector(".criteria");
  const criteriaTask = await page.getAttribute(".task", "data-task");
  const fieldsets = page.locator(".criteria fieldset");
  assert.equal(await fieldsets.count(), 10);
  const first = fieldsets.nth(0), second = fieldsets.nth(1);
  await first.locator('input[name="contrast"]').check();
  await first.locator('input[name="scale"]').check();
  await first.locator('input[name="text"]').fill("<b>density</b> & shape");
  await second.locator('input[name="sharpness"]').check();
  const firstId = await first.getAttribute("data-id"), secondId = await second.getAttribute("data-id");
  await page.click("#continue");

  await page.waitForSelector(".questionnaire");
  await page.check('input[name="confidence"][value="high"]');
  await page.fill('textarea[name="comments"]', "=HYPERLINK(\"x\") clear enough");
  await page.click("#continue");
  await page.waitForSelector("#completion-code").catch(async (e) => { console.log(await page.textContent("main")); throw e; });
  assert.equal(await page.textContent("#completion-code"), "C0DE-10");

  const [p] = exportResponses(server.db);
  const real = realIds(dir, server.db), realId = (id) => real([[id]])[0][0];
  assert.equal(p.status, "completed");
  assert.deepEqual(p.recruitment, { PROLIFIC_PID: "pid-42", STUDY_ID: "st-1" });
  assert.equal(p.trials.length, 2);
  p.trials.forEach((trial, i) => {
    assert.equal(trial.task, expected[i].task);
    assert.equal(trial.position, i + 1);
    assert.deepEqual(trial.ranking, real(expected[i].ranking));
    assert.ok(trial.client_duration_ms > 0 && trial.server_duration_ms > 0, "durations are recorded");
    assert.equal(trial.report_errors, undefined, `the page's reports pass their check (${JSON.stringify(trial.report_errors)})`);
  });
  assert.deepEqual(p.assignment.task_order.slice(0, 2), expected.map((e) => e.task));
  assert.equal(criteriaTask, `criteria-${expected[1].task}`, "the criteria form asks about the second set");
  assert.deepEqual(p.criteria[realId(firstId)], { contrast: true, sharpness: false, scale: true, text: "<b>density</b> & shape" });
  assert.deepEqual(p.criteria[realId(secondId)], { contrast: false, sharpness: true, scale: false, text: "" });
  assert.equal(Object.keys(p.criteria).length, 10);
  assert.deepEqual(p.questionnaire, { confidence: "high", comments: "=HYPERLINK(\"x\") clear enough" });
  assert.equal(p.forms.length, 2);

  // The dashboard shows the free text nowhere as markup and the live statistics are there.
  const admin = await context.newPage();
  await admin.goto(server.url + "admin");
  await admin.fill("#secret", server.secret);
  await admin.click("#login button");
  await admin.waitForSelector("#tasks table");
  assert.match(await admin.textContent("#tasks"), /z-scores: S1/);
  assert.equal(await admin.locator("#main b").count(), 0);
  assert.equal(await admin.locator(".report-errors").count(), 0, "no answer came with a report left out");
  // A second participant whose page sends a malformed report: the answer is stored, the report
  // left out, and the dashboard says so.
  const json = (r) => r.json();
  const session = await fetch(server.url + "api/session", { method: "POST", headers: { "Content-Type": "application/json" }, body: "{}" }).then(json);
  const auth = { "Content-Type": "application/json", Authorization: `Bearer ${session.token}` };
  const shown = (await fetch(server.url + "api/state", { headers: auth }).then(json)).tasks[0];
  const stored = await fetch(server.url + "api/answer", { method: "POST", headers: auth, body: JSON.stringify({
    trial_id: "trial-bad-playback", position: 1, task: shown.id, client_duration_ms: 10,
    ranking: shown.items.map((it) => [it.id]), playback: { seeks: 2.5 } }) });
  assert.equal(stored.status, 200, await stored.text());
  await admin.reload();
  await admin.waitForSelector("#tasks .report-errors");
  assert.match(await admin.textContent(".report-errors"), new RegExp(`1 answer \\(${shown.id}: 1\\)`));
  console.log("column ranking: ok");
} finally {
  await context.close();
  await server.stop();
  cleanup(dir);
}
