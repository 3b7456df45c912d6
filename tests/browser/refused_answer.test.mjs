// An answer the server refuses as malformed (a 422, what a bug of the page would get) is not the
// participant's fault: the page says so once, in the participant's language and with the
// study's contact, and brings the unsaved task back before the completion code, so that the
// study still ends with every answer stored.
import assert from "node:assert/strict";
import { makeStudy, startServer, launch, cleanup, waitTask, shot, exportResponses } from "./harness.mjs";

const dir = makeStudy("choices");
const server = await startServer(dir);
const context = await launch(dir, { viewport: { width: 1366, height: 768 } });

// Every pair of the forced-choice task at `position`: A, then Continue.
async function answerPairs(page, position) {
  await waitTask(page, "forced_choice", { position, timeout: 120000 });
  const n = Number((await page.textContent(".fc-counter")).match(/(\d+)\D*$/)[1]);
  for (let i = 1; i <= n; i++) {
    await page.waitForFunction((k) => document.querySelector(".fc-counter")?.textContent.startsWith(`Paire ${k} `) && !document.querySelector(".task.preparing"), i);
    await page.click(".fc-option >> nth=0");
    await page.click("#continue");
  }
}

try {
  const page = await context.newPage();
  page.on("pageerror", (e) => { throw e; });
  let refusals = 1;  // the first answer only
  await page.route("**/api/answer", (route) => refusals-- > 0
    ? route.fulfill({ status: 422, contentType: "application/json", body: JSON.stringify({ error: "invalid_answer", message: "simulated" }) })
    : route.continue());
  await page.goto(server.url + "?lang=fr");
  await page.click("#agree");
  await page.click("#start");
  await answerPairs(page, 1);
  const notice = await page.waitForSelector("#answer-refused");
  assert.equal(await notice.getAttribute("role"), "alert");
  const text = await notice.textContent();
  assert.ok(text.includes("n'a pas pu être enregistrée") && text.includes("test@example.org"), `the notice, in French, with the contact: ${text}`);
  await shot(page, "refused-answer");
  // The rest of the study; the refused task comes back before the code.
  await answerPairs(page, 2);
  await page.waitForSelector(".questionnaire");
  await page.check('input[name="confidence"][value="high"]');
  await page.click("#continue");
  await answerPairs(page, 1);
  await answerPairs(page, 2);
  await page.waitForSelector(".questionnaire");
  await page.check('input[name="confidence"][value="high"]');
  await page.click("#continue");
  await page.waitForSelector("#completion-code", { timeout: 60000 });
  assert.equal(await page.locator("#answer-refused").count(), 1, "said once");
  const [p] = exportResponses(server.db);
  assert.equal(p.status, "completed");
  assert.equal(p.trials.length, 2, "both forced-choice tasks stored");
  assert.deepEqual(p.trials.map((t) => t.position), [1, 2]);
  console.log("refused answer: ok");
} finally {
  await context.close();
  await server.stop();
  cleanup(dir);
}
