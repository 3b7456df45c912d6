// The two-alternative forced choice (forced_choice) as a participant does it, at 1366×768 (mouse),
// 1920×1080 in French (keyboard) and on a 390×844 phone (touch, a throttled network): one pair at
// a time, the question in words, the two items labelled A (left) and B (right; stacked A above B
// on the phone), drawn at the display scale, videos looping
// together, Continue only once one is chosen, no item id or method name on the page; then the
// export holds each choice with the sides shown, under the real ids.
import assert from "node:assert/strict";
import { readFileSync } from "node:fs";
import { join } from "node:path";
import { makeStudy, startServer, launch, cleanup, axe, throttle, waitTask, shot, unblinding, visibleNames, blindIds, exportResponses, editStudy } from "./harness.mjs";

const dir = makeStudy("choices");
// 64×48 stimuli at 8 device pixels per pixel: side by side on a computer, stacked on the phone.
// With the per-move event log on, as a study may ask: each pick is logged (type "choose").
editStudy(dir, (s) => { s.display.scale = 8; s.log_events = true; });
const study = JSON.parse(readFileSync(join(dir, "study", "study.json"), "utf8"));
const blind = unblinding(dir);
const server = await startServer(dir);
const manifest = JSON.parse(readFileSync(join(dir, "study", "manifest.json"), "utf8"));
const opaque = blindIds(server.db);
const realOf = new Map(manifest.items.map((it) => [opaque(it.id), it.id]));

const viewports = [
  { name: "1366x768", lang: "en", how: "mouse", options: { viewport: { width: 1366, height: 768 } } },
  { name: "1920x1080", lang: "fr", how: "keys", options: { viewport: { width: 1920, height: 1080 } } },
  { name: "phone", lang: "en", how: "touch", options: { viewport: { width: 390, height: 844 }, isMobile: true, hasTouch: true, deviceScaleFactor: 3 } },
];
const expected = [];  // per participant: per task the [left, right, chosen] real ids
try {
  for (const vp of viewports) {
    const context = await launch(join(dir, `profile-${vp.name}`), vp.options);
    const page = await context.newPage();
    page.on("pageerror", (e) => { throw e; });
    const apiBodies = [];
    page.on("response", async (r) => { if (r.url().includes("/api/")) apiBodies.push(await r.text().catch(() => "")); });
    await page.goto(server.url + `?lang=${vp.lang}`);
    await page.click("#agree");
    if (vp.how === "touch") await throttle(context, page, 25000);  // the videos arrive slowly
    await page.click("#start");
    const mine = [];
    for (const [position, task] of study.tasks.slice(0, 2).entries()) {
      const n = task.pairs ? task.pairs.length : (task.items.length * (task.items.length - 1)) / 2;
      const choices = [];
      for (let i = 0; i < n; i++) {
        await waitTask(page, "forced_choice", { position: position + 1, timeout: 120000 });
        await page.waitForFunction((k) => document.querySelector(".fc-counter")?.textContent.includes(`${k}`) && !document.querySelector(".task.preparing"), i + 1);
        const where = `${vp.name} task ${position + 1} pair ${i + 1}`;
        assert.equal(await page.textContent(".prompt"), task.prompt[vp.lang], `${where}: the question in words`);
        assert.ok((await page.textContent(".fc-counter")).includes(String(n)), `${where}: which pair of how many`);
        const options = await page.$$eval(".fc-option", (bs) => bs.map((b) => { const r = b.getBoundingClientRect(); return { id: b.dataset.id, label: b.textContent, x: r.x, y: r.y, bottom: r.bottom, right: r.right }; }));
        assert.equal(options.length, 2, `${where}: two items`);
        const widths = await page.$$eval(".fc-option", (bs) => bs.map((b) => b.getBoundingClientRect().width));
        assert.ok(Math.abs(widths[0] - widths[1]) < 1, `${where}: both cards the same size (${widths})`);
        assert.ok(options[0].label.includes("A") && options[1].label.includes("B"), `${where}: labelled A and B (${options.map((o) => o.label)})`);
        const layout = await page.getAttribute(".task", "data-layout");
        assert.equal(layout, vp.how === "touch" ? "stacked" : "side_by_side", `${where}: layout`);
        const drawn = await page.$eval(".fc-option .judged", (m) => m.getBoundingClientRect().width * devicePixelRatio);
        assert.ok(Math.abs(drawn - 64 * 8) < 1, `${where}: drawn at the display scale (${drawn} device px)`);
        if (layout === "side_by_side") assert.ok(options[0].right <= options[1].x, `${where}: A is left of B`);
        else assert.equal(layout, "stacked", `${where}: layout ${layout}`), assert.ok(options[0].bottom <= options[1].y, `${where}: A above B`);
        const vh = await page.evaluate(() => innerHeight);
        assert.ok(options[1].bottom <= vh || vp.how === "touch", `${where}: both items in the window`);
        assert.equal(await page.locator("#continue").isDisabled(), true, `${where}: Continue waits for a choice`);
        const hint = await page.textContent("#continue-hint");
        assert.ok(hint.includes(vp.how === "touch" ? "Tap" : vp.lang === "fr" ? "touche" : "press the key"), `${where}: the hint fits the input (${hint})`);
        if (task.items && i === 0) {
          const sync = await page.$$eval("video", (vs) => ({ n: vs.length, playing: vs.every((v) => !v.paused && v.loop), spread: Math.max(...vs.map((v) => v.currentTime)) - Math.min(...vs.map((v) => v.currentTime)) }));
          assert.equal(sync.n, 2, `${where}: two videos`);
          assert.ok(sync.playing && sync.spread < 0.5, `${where}: the videos loop together (${JSON.stringify(sync)})`);
        }
        if (i === 0) {
          assert.deepEqual(await axe(page), [], `${where}: axe`);
          await shot(page, `choice-${vp.name}-task${position + 1}`);
        }
        blind.check(await visibleNames(page), where);
        blind.check([await page.textContent("body")], `${where} text`);
        const pick = (i + position) % 2;  // A, B, A, … shifted per task
        if (vp.how === "mouse") await page.click(`.fc-option >> nth=${pick}`);
        else if (vp.how === "keys") await page.keyboard.press(pick ? "b" : "a");
        else await page.tap(`.fc-option >> nth=${pick}`);
        assert.equal(await page.getAttribute(`.fc-option >> nth=${pick}`, "aria-pressed"), "true", `${where}: the choice shows`);
        if (i === 0) await shot(page, `choice-${vp.name}-task${position + 1}-chosen`);
        choices.push([realOf.get(options[0].id), realOf.get(options[1].id), realOf.get(options[pick].id)]);
        if (vp.how === "keys") { await page.focus("#continue"); await page.keyboard.press("Enter"); } else await page.click("#continue");
      }
      mine.push(choices);
    }
    await page.waitForSelector(".questionnaire");
    await page.check('input[name="confidence"][value="high"]');
    await page.click("#continue");
    await page.waitForSelector("#completion-code", { timeout: 60000 });
    assert.equal(await page.textContent("#completion-code"), "C0DE-2AFC");
    blind.check(apiBodies, `${vp.name}: API responses`);
    expected.push(mine);
    await context.close();
  }
  const exported = exportResponses(server.db);
  assert.equal(exported.length, 3);
  for (const [k, p] of exported.entries()) {
    assert.equal(p.status, "completed");
    assert.deepEqual(p.trials.map((t) => t.choices.map((c) => [c.left, c.right, c.chosen])), expected[k], `participant ${k + 1}: the choices as made`);
    for (const [i, t] of p.trials.entries()) {
      assert.equal(t.report_errors, undefined, `participant ${k + 1} task ${i + 1}: the page's reports pass their check (${JSON.stringify(t.report_errors)})`);
      const picks = (t.events || []).filter((e) => e.type === "choose");
      assert.ok(picks.length >= t.choices.length, `participant ${k + 1} task ${i + 1}: a "choose" event per pick (${JSON.stringify(t.events)})`);
      assert.ok(picks.every((e) => manifest.items.some((it) => it.id === e.item)), `participant ${k + 1} task ${i + 1}: events name real ids`);
      // The playback record covers every pair of a task of videos, not only the last one.
      const videos = study.tasks[i].items ? 2 * t.choices.length : 0;
      if (videos) assert.equal(t.playback.clips, videos, `participant ${k + 1} task ${i + 1}: clips of every pair (${JSON.stringify(t.playback)})`);
    }
  }
  const csv = exportResponses(server.db, "csv").trim().split("\n");
  assert.equal(csv.filter((l) => /,choice,/.test(l)).length, 3 * 5, "one CSV row per pair");
} finally {
  await server.stop();
  cleanup(dir);
}
