// The participant's way through a study: consent (agree or decline), instructions, the tasks,
// the thank-you page. Each task starts only once every file it shows is in memory (preload.js),
// and the next task downloads in the background meanwhile. Every answer goes into a queue kept
// in localStorage and is re-sent until the server confirms it (the server treats a repeated
// trial_id as the same answer), so a reload, a lost connection or a crash of the browser loses
// nothing; the completion code is shown only once the server holds every answer.
"use strict";

const main = document.getElementById("main");
const announceEl = document.getElementById("announce");
const saveStatus = document.getElementById("save-status");
let study = null, state = null, token = null, lang = "en";
const key = (name) => `percept:${study.id}:${name}`;

function announce(text) { announceEl.textContent = ""; setTimeout(() => { announceEl.textContent = text; }, 10); }

async function api(method, path, body) {
  const headers = { "Content-Type": "application/json", Accept: "application/json" };
  if (token) headers.Authorization = `Bearer ${token}`;
  const res = await fetch(path, { method, headers, body: body ? JSON.stringify(body) : undefined, cache: "no-store" });
  let json = null;
  try { json = await res.json(); } catch (_) { /* empty body */ }
  return { status: res.status, json };
}

// ---- the resend queue -------------------------------------------------------------------
const queue = {
  load() { try { return JSON.parse(localStorage.getItem(key("queue")) || "[]"); } catch (_) { return []; } },
  store(items) { localStorage.setItem(key("queue"), JSON.stringify(items)); },
  push(answer) { const q = this.load(); q.push(answer); this.store(q); },
  flushing: null, delay: 1000, wake: null,
  // Sends the queue in order; resolves when it is empty.
  flush() {
    if (!this.flushing) this.flushing = this.run().finally(() => { this.flushing = null; });
    return this.flushing;
  },
  async run() {
    for (;;) {
      const q = this.load();
      showSaveStatus(q.length);
      if (!q.length) break;
      let r;
      try { r = await api("POST", "/api/answer", q[0]); } catch (_) { r = { status: 0 }; }
      if (r.status === 200) {
        this.store(this.load().slice(1));
        // The reply says where the participant stands; the tasks are those already loaded.
        state.answered = r.json.answered;
        state.status = r.json.status;
        if (r.json.completion) state.completion = r.json.completion;
        this.delay = 1000;
      } else if (r.status >= 400 && r.status < 500 && r.status !== 408 && r.status !== 429) {
        // Refused for good (e.g. this position already holds an answer): keep going.
        console.warn("answer refused", r.status, r.json);
        this.store(this.load().slice(1));
        if (r.status === 400 || r.status === 422) answerRefused();
        if (r.status === 401) break;
      } else {
        saveStatus.textContent = t(lang, "offline");
        await new Promise((ok) => { this.wake = ok; setTimeout(ok, this.delay); });
        this.delay = Math.min(this.delay * 2, 15000);
      }
    }
  },
};
// Back online: resend now rather than at the end of the backoff.
window.addEventListener("online", () => { queue.delay = 1000; if (queue.wake) queue.wake(); queue.flush(); });

// A 400 or 422 means the page sent what the server cannot take: a fault of the page, not of
// the participant, who is told so once, with the study's contact (the unsaved task comes back
// before the end, see finish()).
function answerRefused() {
  if (document.getElementById("answer-refused")) return;
  const contact = study.texts.contact ? study.texts.contact[lang] : "";
  main.before(el("p", { class: "notice", id: "answer-refused", role: "alert", text: [t(lang, "refused"), contact].filter(Boolean).join(" ") }));
}

function showSaveStatus(pending) {
  saveStatus.textContent = pending ? t(lang, "pending", { n: pending }) : (state && state.answered ? t(lang, "saved") : "");
}

function uuid() {
  if (crypto.randomUUID) return crypto.randomUUID();
  const b = crypto.getRandomValues(new Uint8Array(16));
  return [...b].map((x) => x.toString(16).padStart(2, "0")).join("");
}

// ---- pages ---------------------------------------------------------------------------------
// Layouts are re-chosen whenever the space for the task changes (window, full screen, a
// scroll bar appearing).
let resizeHandlers = [];
let lastSize = "";
new ResizeObserver(() => {
  const size = `${main.clientWidth}x${window.innerHeight}`;
  if (size === lastSize) return;  // only the space matters, not the content's height
  lastSize = size;
  for (const f of resizeHandlers) f();
}).observe(main);
window.addEventListener("resize", () => { lastSize = ""; for (const f of resizeHandlers) f(); });

function page(...children) {
  resizeHandlers = [];
  main.replaceChildren(...children.filter(Boolean));
  main.focus({ preventScroll: true });
  window.scrollTo(0, 0);
}

function setTitle(text) { const h = document.getElementById("title"); h.textContent = text; h.title = text; }

function setProgress(done, total) {
  const bar = document.getElementById("progress");
  const label = total ? `${t(lang, "task")} ${Math.min(done + 1, total)} ${t(lang, "of")} ${total}` : "";
  bar.setAttribute("aria-label", t(lang, "progress"));
  bar.setAttribute("aria-valuemax", String(total || 1));
  bar.setAttribute("aria-valuenow", String(done));
  bar.setAttribute("aria-valuetext", label);
  document.getElementById("progress-fill").style.width = total ? `${(100 * done) / total}%` : "0";
  document.getElementById("progress-text").textContent = total ? `${Math.min(done + 1, total)}/${total}` : "";
}

function section(title, text) { return text ? el("section", { class: "notice-text" }, el("h2", { text: title }), textBlock(text)) : null; }

// A page that ends the visit without completing: the study's return or screen-out code (and
// its redirect), when the study has one.
function exitPage(content, exit) {
  const children = [].concat(content);
  document.getElementById("progress").style.visibility = "hidden";  // no tasks to count here
  if (exit && exit.code) children.push(el("p", { text: t(lang, "exit_code") }), el("p", { class: "code", id: "exit-code", text: exit.code }));
  if (exit && exit.redirect) {  // a link too: for a browser that stops the redirect
    children.push(el("p", { text: t(lang, "redirecting") }), el("p", {}, el("a", { id: "exit-link", href: exit.redirect, text: t(lang, "go_now") })));
    setTimeout(() => { location.href = exit.redirect; }, 5000);
  }
  page(...children);
}

function consentPage() {
  const langs = el("div", { class: "languages", role: "group", "aria-label": "Language / Langue" });
  for (const l of study.languages) {
    const b = el("button", { type: "button", "data-lang": l, "aria-pressed": String(l === lang), lang: l, text: l.toUpperCase() });
    b.addEventListener("click", () => { lang = l; document.documentElement.lang = l; consentPage(); });
    langs.appendChild(b);
  }
  const agree = el("button", { type: "button", class: "primary", id: "agree", text: t(lang, "agree") });
  const decline = el("button", { type: "button", id: "decline", text: t(lang, "decline") });
  agree.addEventListener("click", async () => {
    agree.disabled = true;
    const params = new URLSearchParams(location.search), recruitment = {};
    for (const p of study.recruitment_params) if (params.has(p)) recruitment[p] = params.get(p);
    const r = await api("POST", "/api/session", { language: lang, recruitment, environment: display.environment() });
    if (r.status === 409 && r.json && r.json.error === "study_full")
      return exitPage(el("p", { class: "notice", id: "study-full", role: "alert", text: t(lang, "study_full") }), r.json.return);
    if (r.status !== 201 && r.status !== 200) { agree.disabled = false; return fail(r); }  // 200: resumed
    token = r.json.token;
    localStorage.setItem(key("token"), token);
    state = r.json.state;
    instructionsPage();
  });
  decline.addEventListener("click", () => {
    // The default text says what comes next: the redirect when there is one, else closing.
    const redirects = Boolean(study.return && study.return.redirect);
    const text = study.texts.declined ? study.texts.declined[lang] : t(lang, redirects ? "declined_redirect" : "declined_default");
    exitPage([el("h2", { id: "declined", text: t(lang, "declined_title") }), textBlock(text)], study.return);
  });
  setTitle(study.texts.title[lang]);
  const warning = display.viewportProblem(lang);
  page(langs, textBlock(study.texts.consent[lang]),
    section(t(lang, "data"), study.texts.data_notice && study.texts.data_notice[lang]),
    section(t(lang, "contact"), study.texts.contact && study.texts.contact[lang]),
    warning ? el("p", { class: "notice", role: "status", text: warning }) : null,
    el("div", { class: "choices" }, agree, decline));
}

// The study's instructions, then how to answer (every input path) and the direction of every
// kind of ranking in this participant's sequence, with the study's example figures.
async function instructionsPage() {
  const start = el("button", { type: "button", class: "primary", id: "start", text: t(lang, "start") });
  start.addEventListener("click", () => { localStorage.setItem(key("instructed"), "1"); next(); });
  const how = el("section", { class: "how" }, el("h2", { text: t(lang, "how_title") }),
    el("ul", {}, el("li", { text: t(lang, "how_drag") }), el("li", { text: t(lang, "how_tap") }), el("li", { text: t(lang, "how_keys") })));
  const seen = new Set(), directions = el("ul", { class: "directions" });
  const examples = [];
  for (const task of state.tasks) {
    if (!task.ends) continue;
    const k = `${task.prompt}\n${task.ends.first}\n${task.ends.last}`;
    if (seen.has(k)) continue;
    seen.add(k);
    directions.appendChild(el("li", {}, el("q", { text: task.prompt }), " ", t(lang, "how_direction", task.ends)));
    for (const ex of task.examples || []) if (!examples.some((e) => e.image === ex.image)) examples.push(ex);
  }
  if (seen.size) how.appendChild(directions);
  const urls = examples.length ? await preload.task(examples.map((e) => ({ url: e.image, bytes: 0 }))) : new Map();
  const figs = examples.length ? examplesBlock({ examples }, { urls, lang }, true) : null;
  page(textBlock(state.texts.instructions), figs, how, start);
  prefetch(nextPosition());
}

function fail(r) {
  page(el("p", { class: "error", role: "alert", text: `${t(lang, "error")} ${(r.json && r.json.message) || r.status}` }));
}

// The next task: the first one neither confirmed by the server nor waiting in the queue.
function nextPosition() {
  let pos = state.answered;
  for (const a of queue.load()) pos = Math.max(pos, a.position);
  return pos + 1;
}

// Starts downloading the task at `pos` (and keeps only its files and the current one's).
function prefetch(pos, keep = []) {
  const task = state.tasks[pos - 1];
  if (!task) return null;
  const files = taskFiles(task);
  preload.release(new Set([...keep, ...files.map((f) => f.url)]));
  return files.length ? preload.task(files) : null;
}

// Shows the download of a task's files; resolves with their object URLs.
async function loadPhase(task, pos) {
  const files = taskFiles(task);
  if (!files.length) return new Map();
  const bar = el("progress", { id: "load-progress", max: "1", value: "0", "aria-label": t(lang, "loading") });
  const status = el("p", { id: "load-status", role: "status" });
  const wait = el("p", { class: "notice", id: "load-waiting", hidden: "" , text: t(lang, "waiting_net") });
  let shownAt = 0;
  const timer = setTimeout(() => { shownAt = Date.now(); page(el("div", { class: "loading" }, el("h2", { text: `${t(lang, "loading")} (${t(lang, "task")} ${pos} ${t(lang, "of")} ${state.tasks.length})` }), bar, status, wait)); }, 150);
  try {
    return await preload.task(files, (received, total, waiting) => {
      bar.max = Math.max(total, 1);
      bar.value = received;
      status.textContent = total ? `${formatBytes(received)} / ${formatBytes(total)} ${t(lang, "loaded")}` : "";
      wait.hidden = !(waiting || !navigator.onLine);
    });
  } finally {
    clearTimeout(timer);
    if (shownAt && Date.now() - shownAt < 300) await new Promise((ok) => setTimeout(ok, 300 - (Date.now() - shownAt)));
  }
}

let current = null;
async function next() {
  if (current && current.clock) current.clock.stop();
  const pos = nextPosition(), total = state.tasks.length;
  setProgress(pos - 1, total);
  if (pos > total) return finish();
  const task = state.tasks[pos - 1];
  let urls;
  try {
    urls = await loadPhase(task, pos);
  } catch (e) {
    return loadFailed();
  }
  const root = el("div", { class: `task task-${task.type}`, "data-position": String(pos), "data-task": task.id });
  page(root);
  const draftKey = key(`draft:${token.slice(0, 12)}:${pos}`), viewKey = key(`view:${token.slice(0, 12)}:${pos}`);
  let draft = null;
  try { draft = JSON.parse(localStorage.getItem(draftKey) || "null"); } catch (_) { /* none */ }
  let finished = false, shown = 0;
  const events = [];
  const ctx = current = {
    lang, draft, announce, urls, layout: "", scales: [],
    started() {
      shown = performance.now();
      if (!localStorage.getItem(viewKey)) localStorage.setItem(viewKey, String(Date.now()));
      prefetch(pos + 1, taskFiles(task).map((f) => f.url));
    },
    save(d) { localStorage.setItem(draftKey, JSON.stringify(d)); },
    onResize(f) { resizeHandlers.push(f); },
    log(type, node, to) {
      if (!study.log_events || events.length >= 5000) return;
      const e = { t: Math.max(0, Math.round(performance.now() - shown)), type };
      if (node && node.dataset && node.dataset.id) e.item = node.dataset.id;
      if (to) e.to = String(to).slice(0, 64);
      events.push(e);
    },
    loadFailed,
    done(payload) {
      if (finished) return;
      finished = true;
      const first = Number(localStorage.getItem(viewKey) || Date.now());
      const answer = { trial_id: uuid(), position: pos, task: task.id, client_duration_ms: Math.max(0, Date.now() - first), ...payload };
      answer.display = display.answerDisplay(root, ctx.layout, ctx.scales);
      if (ctx.clock) answer.playback = ctx.clock.report();
      if (study.log_events) {
        answer.events = events;
        const move = events.find((e) => e.type === "move");
        if (move) answer.first_move_ms = move.t;
      }
      if (ctx.clock) ctx.clock.stop();
      queue.push(answer);
      localStorage.removeItem(draftKey);
      localStorage.removeItem(viewKey);
      queue.flush();
      next();
    },
  };
  await TASK_KINDS[task.type](root, task, ctx);
}

function loadFailed() {
  const retry = el("button", { type: "button", text: t(lang, "retry") });
  retry.addEventListener("click", () => location.reload());
  page(el("p", { class: "error", role: "alert", text: t(lang, "loadfail") }), retry);
}

async function finish() {
  setProgress(state.tasks.length, state.tasks.length);
  page(el("p", { class: "saving", role: "status", text: t(lang, "saving") }));
  await queue.flush();
  if (!state.completion) {  // a refused answer: ask the server where we stand
    const r = await api("GET", "/api/state");
    if (r.status === 200) state = r.json;
    if (!state.completion) return next();
  }
  const c = state.completion;
  const children = [textBlock(state.texts.thanks), el("p", { text: t(lang, "code") }), el("p", { class: "code", id: "completion-code", text: c.code })];
  if (c.redirect) {
    children.push(el("p", { text: t(lang, "redirecting") }));
    setTimeout(() => { location.href = c.redirect; }, 5000);
  }
  page(...children);
}

function setLanguage(l) {
  lang = l;
  document.documentElement.lang = l;
}

async function boot() {
  const r = await api("GET", "/api/study");
  if (r.status !== 200) return fail(r);
  study = r.json;
  display.configure(study.display);
  setLanguage(new URLSearchParams(location.search).get("lang") || navigator.language.slice(0, 2));
  if (!study.languages.includes(lang)) setLanguage(study.languages[0]);
  setTitle(study.texts.title[lang]);
  document.querySelector(".bar").appendChild(display.fullscreenButton(lang));
  if (!display.phones && display.isPhone())
    return exitPage(el("p", { class: "notice", id: "phone-refused", role: "alert", text: t(lang, "phone_refused") }), study.screen_out);
  token = localStorage.getItem(key("token"));
  if (token) {
    const s = await api("GET", "/api/state");
    if (s.status === 200) {
      state = s.json;
      setLanguage(state.language);
      setTitle(state.texts.title);
      queue.flush();
      if (state.answered === 0 && !queue.load().length && !localStorage.getItem(key("instructed"))) return instructionsPage();
      return next();
    }
    if (s.status === 401) { localStorage.removeItem(key("token")); token = null; }
    else return fail(s);
  }
  consentPage();
}

boot().catch((e) => page(el("p", { class: "error", role: "alert", text: `${t(lang, "error")} ${e.message}` })));
