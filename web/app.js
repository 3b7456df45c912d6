// The participant's way through a study: consent, instructions, the tasks, the thank-you page.
// Every answer goes into a queue kept in localStorage and is re-sent until the server confirms
// it (the server treats a repeated trial_id as the same answer), so a reload, a lost connection
// or a crash of the browser loses nothing; the completion code is shown only once the server
// holds every answer.
"use strict";

const main = document.getElementById("main");
const announceEl = document.getElementById("announce");
const saveStatus = document.getElementById("save-status");
let study = null, state = null, token = null, lang = "en";
const key = (name) => `percept:${study.id}:${name}`;

function announce(text) { announceEl.textContent = ""; setTimeout(() => { announceEl.textContent = text; }, 10); }

async function api(method, path, body) {
  const headers = { "Content-Type": "application/json" };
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
  flushing: null, delay: 1000, waiters: [],
  // Sends the queue in order; resolves when it is empty.
  flush() {
    if (!this.flushing) this.flushing = this.run().finally(() => { this.flushing = null; });
    return this.flushing;
  },
  async run() {
    {
      for (;;) {
        const q = this.load();
        showSaveStatus(q.length);
        if (!q.length) break;
        let r;
        try { r = await api("POST", "/api/answer", q[0]); } catch (_) { r = { status: 0 }; }
        if (r.status === 200) {
          this.store(this.load().slice(1));
          state = r.json.state;
          this.delay = 1000;
        } else if (r.status >= 400 && r.status < 500 && r.status !== 408 && r.status !== 429) {
          // Refused for good (e.g. this position already holds an answer): keep going.
          console.warn("answer refused", r.status, r.json);
          this.store(this.load().slice(1));
          if (r.status === 401) break;
        } else {
          saveStatus.textContent = t(lang, "offline");
          await new Promise((ok) => setTimeout(ok, this.delay));
          this.delay = Math.min(this.delay * 2, 15000);
        }
      }
    }
  },
};
window.addEventListener("online", () => queue.flush());

function showSaveStatus(pending) {
  saveStatus.textContent = pending ? `${pending} ${t(lang, "pending")}` : (state && state.answered ? t(lang, "saved") : "");
}

function uuid() {
  if (crypto.randomUUID) return crypto.randomUUID();
  const b = crypto.getRandomValues(new Uint8Array(16));
  return [...b].map((x) => x.toString(16).padStart(2, "0")).join("");
}

// ---- pages ---------------------------------------------------------------------------------
function page(...children) { main.replaceChildren(...children); main.focus({ preventScroll: true }); window.scrollTo(0, 0); }

function setProgress(done, total) {
  const bar = document.getElementById("progress");
  bar.setAttribute("aria-valuemax", String(total));
  bar.setAttribute("aria-valuenow", String(done));
  document.getElementById("progress-fill").style.width = total ? `${(100 * done) / total}%` : "0";
  document.getElementById("progress-text").textContent = total ? `${t(lang, "task")} ${Math.min(done + 1, total)} ${t(lang, "of")} ${total}` : "";
}

function textBlock(text) { return el("div", { class: "text" }, ...text.split(/\n\n+/).map((p) => el("p", { text: p }))); }

function consentPage() {
  const langs = el("div", { class: "languages", role: "group", "aria-label": "Language" });
  for (const l of study.languages) {
    const b = el("button", { "data-lang": l, "aria-pressed": String(l === lang), text: l.toUpperCase() });
    b.addEventListener("click", () => { lang = l; document.documentElement.lang = l; consentPage(); });
    langs.appendChild(b);
  }
  const agree = el("button", { class: "primary", id: "agree", text: t(lang, "agree") });
  agree.addEventListener("click", async () => {
    agree.disabled = true;
    const params = new URLSearchParams(location.search), recruitment = {};
    for (const p of study.recruitment_params) if (params.has(p)) recruitment[p] = params.get(p);
    const r = await api("POST", "/api/session", { language: lang, recruitment });
    if (r.status !== 201) { agree.disabled = false; return fail(r); }
    token = r.json.token;
    localStorage.setItem(key("token"), token);
    state = r.json.state;
    instructionsPage();
  });
  document.getElementById("title").textContent = study.texts.title[lang];
  page(langs, textBlock(study.texts.consent[lang]), agree);
}

function instructionsPage() {
  const start = el("button", { class: "primary", id: "start", text: t(lang, "start") });
  start.addEventListener("click", () => { localStorage.setItem(key("instructed"), "1"); next(); });
  page(textBlock(state.texts.instructions), start);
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

async function next() {
  const pos = nextPosition(), total = state.tasks.length;
  setProgress(pos - 1, total);
  if (pos > total) return finish();
  const task = state.tasks[pos - 1];
  const root = el("div", { class: `task task-${task.type}`, "data-position": String(pos), "data-task": task.id });
  page(root);
  const draftKey = key(`draft:${token.slice(0, 12)}:${pos}`), viewKey = key(`view:${token.slice(0, 12)}:${pos}`);
  let draft = null;
  try { draft = JSON.parse(sessionStorage.getItem(draftKey) || localStorage.getItem(draftKey) || "null"); } catch (_) { /* none */ }
  const started = () => { if (!localStorage.getItem(viewKey)) localStorage.setItem(viewKey, String(Date.now())); };
  if (!(task.type === "row_ranking" && task.items.some((i) => i.kind === "video"))) started();
  let finished = false;
  const ctx = {
    lang, draft, announce, started,
    save(d) { localStorage.setItem(draftKey, JSON.stringify(d)); },
    done(payload) {
      if (finished) return;
      finished = true;
      const first = Number(localStorage.getItem(viewKey) || Date.now());
      queue.push({ trial_id: uuid(), position: pos, task: task.id, client_duration_ms: Math.max(0, Date.now() - first), ...payload });
      localStorage.removeItem(draftKey);
      localStorage.removeItem(viewKey);
      queue.flush();
      next();
    },
  };
  await RENDERERS[task.type](root, task, ctx);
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

async function boot() {
  const r = await api("GET", "/api/study");
  if (r.status !== 200) return fail(r);
  study = r.json;
  lang = new URLSearchParams(location.search).get("lang") || navigator.language.slice(0, 2);
  if (!study.languages.includes(lang)) lang = study.languages[0];
  document.documentElement.lang = lang;
  document.getElementById("title").textContent = study.texts.title[lang];
  token = localStorage.getItem(key("token"));
  if (token) {
    const s = await api("GET", "/api/state");
    if (s.status === 200) {
      state = s.json;
      lang = state.language;
      document.documentElement.lang = lang;
      document.getElementById("title").textContent = state.texts.title;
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
