// The pages that end a visit without completing (study.json `return`, `screen_out`,
// `max_participants`, `display.phones`): what the participant reads, the code shown for the
// recruitment site, and the redirect to it. At 1366×768, 1920×1080 and on a 390×844 phone over
// a throttled network (screenshots when PERCEPT_SCREENSHOTS names a folder).
import assert from "node:assert/strict";
import { join } from "node:path";
import { makeStudy, startServer, launch, cleanup, editStudy, throttle, shot, axe } from "./harness.mjs";

const recruiter = "https://recruit.example";
const exits = {
  return: { code: "RET-4821", redirect: `${recruiter}/return?cc=RET-4821` },
  screen_out: { code: "SCR-0917", redirect: `${recruiter}/screen-out?cc=SCR-0917` },
};
const dir = makeStudy("columns");
editStudy(dir, (study) => {
  Object.assign(study, exits, { max_participants: 1 });
  study.display = { ...(study.display || {}), phones: false };
});
const server = await startServer(dir);
const sizes = [
  { name: "1366x768", viewport: { width: 1366, height: 768 } },
  { name: "1920x1080", viewport: { width: 1920, height: 1080 } },
  // The phone's size and a slow link; a fine pointer, so that the page does not refuse it.
  { name: "phone-390x844", viewport: { width: 390, height: 844 }, deviceScaleFactor: 2, slow: true },
];
let profiles = 0;

// Opens the start page in a fresh browser profile; `visit(page)` then acts and checks.
// `noReturnRedirect`: the study as the page gets it has a return code but no redirect.
async function withPage(options, visit) {
  const { slow, name, noReturnRedirect, ...contextOptions } = options;
  const context = await launch(join(dir, `p${profiles++}`), contextOptions);
  try {
    // The recruitment site is not reached: the redirect is caught and answered here.
    await context.route(`${recruiter}/**`, (route) => route.fulfill({ contentType: "text/html", body: "<title>recruitment site</title><p>recruitment site</p>" }));
    if (noReturnRedirect)
      await context.route("**/api/study", async (route) => {
        const response = await route.fetch();
        const study = await response.json();
        delete study.return.redirect;
        await route.fulfill({ response, json: study });
      });
    const page = await context.newPage();
    page.on("pageerror", (e) => { throw e; });
    if (slow) await throttle(context, page, 40 * 1024);
    await page.goto(server.url);
    await visit(page, name);
  } finally {
    await context.close();
  }
}

// The code is shown with the sentence that says what it is for, every line inside the window,
// and then the page goes to the redirect.
async function expectExit(page, exit, shotName) {
  await page.waitForSelector("#exit-code");
  assert.equal((await page.textContent("#exit-code")).trim(), exit.code);
  const text = await page.textContent("main");
  assert.match(text, /Your code for the recruitment site:/);
  assert.match(text, /Returning to the recruitment site in a few seconds/);
  assert.equal(await page.getAttribute("#exit-link", "href"), exit.redirect, "a link for a browser that stops the redirect");
  assert.equal(await page.isVisible("#progress"), false, "no empty progress bar: there are no tasks here");
  const overflow = await page.evaluate(() => [...document.querySelectorAll("main *")]
    .filter((n) => { const r = n.getBoundingClientRect(); return r.width && (r.left < 0 || r.right > document.documentElement.clientWidth + 0.5); })
    .map((n) => `${n.tagName}#${n.id}.${n.className}`));
  assert.deepEqual(overflow, [], "nothing wider than the window");
  assert.deepEqual(await axe(page), []);
  await shot(page, shotName);
  await page.waitForURL(exit.redirect, { timeout: 20000 });
}

try {
  // Declining the consent: nothing is recorded, the return code and its redirect.
  for (const size of sizes)
    await withPage(size, async (page, name) => {
      await page.click("#decline", { timeout: 60000 });
      await page.waitForSelector("#declined");
      assert.equal((await page.textContent("#declined")).trim(), "You are not taking part");
      const text = await page.textContent("main");
      assert.match(text, /You chose not to take part\. Nothing was recorded\. This page takes you back to the recruitment site\./);
      assert.doesNotMatch(text, /close this page/, "a redirect follows: not a page to close");
      await expectExit(page, exits.return, `recruitment-declined-${name}`);
    });
  // The same in French; and without a redirect the page says it can be closed, in both languages.
  const declineIn = async (page, language) => {
    if (language !== "en") await page.click(`[data-lang="${language}"]`, { timeout: 60000 });
    await page.click("#decline", { timeout: 60000 });
    await page.waitForSelector("#declined");
    await page.waitForSelector("#exit-code");
    return page.textContent("main");
  };
  await withPage(sizes[0], async (page) => {
    const text = await declineIn(page, "fr");
    assert.match(text, /Rien n'a été enregistré\. Cette page vous ramène au site de recrutement\./);
    assert.doesNotMatch(text, /fermer cette page/);
    assert.equal(await page.getAttribute("#exit-link", "href"), exits.return.redirect);
  });
  for (const language of ["en", "fr"])
    await withPage({ ...sizes[0], noReturnRedirect: true }, async (page) => {
      const text = await declineIn(page, language);
      assert.match(text, language === "en" ? /Nothing was recorded\. You can close this page\./ : /Rien n'a été enregistré\. Vous pouvez fermer cette page\./);
      assert.doesNotMatch(text, /recruitment site in a few seconds|site de recrutement dans quelques secondes|takes you back|vous ramène/);
      assert.equal(await page.locator("#exit-link").count(), 0, "no redirect, no link");
      assert.equal((await page.textContent("#exit-code")).trim(), exits.return.code);
    });
  let sessions = JSON.parse(await (await fetch(`${server.url}api/admin/summary`, { headers: { Authorization: `Bearer ${server.secret}` } })).text());
  assert.equal(sessions.participants.length, 0, "a decline records nobody");

  // The cap: one participant takes the only place; the next one is told the study is full.
  const first = await fetch(`${server.url}api/session`, { method: "POST", headers: { "Content-Type": "application/json" }, body: JSON.stringify({ language: "en" }) });
  assert.equal(first.status, 201);
  for (const size of sizes)
    await withPage(size, async (page, name) => {
      await page.click("#agree", { timeout: 60000 });
      await page.waitForSelector("#study-full");
      assert.match(await page.textContent("#study-full"), /all the participants it needs.*return this study on the recruitment site/);
      await expectExit(page, exits.return, `recruitment-full-${name}`);
    });
  sessions = JSON.parse(await (await fetch(`${server.url}api/admin/summary`, { headers: { Authorization: `Bearer ${server.secret}` } })).text());
  assert.equal(sessions.participants.length, 1, "a refused start records nobody");

  // A phone (touch, small screen) when the study refuses phones: the screen-out code.
  await withPage({ name: "phone-390x844", viewport: { width: 390, height: 844 }, deviceScaleFactor: 2, isMobile: true, hasTouch: true, slow: true }, async (page, name) => {
    await page.waitForSelector("#phone-refused", { timeout: 60000 });
    assert.match(await page.textContent("#phone-refused"), /needs a computer or a tablet/);
    assert.equal(await page.locator("#agree").count(), 0, "no consent to give on a refused device");
    await expectExit(page, exits.screen_out, `recruitment-screen-out-${name}`);
  });
  console.log("recruitment: ok");
} finally {
  await server.stop();
  cleanup(dir);
}
