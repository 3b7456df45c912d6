// forced_choice: a two-alternative forced choice. One pair at a time, its two items side by side
// (A on the left, B on the right; stacked A above B when the window is too narrow), videos
// looping on one shared clock. The participant picks one (a click or tap on it, or the keys
// A/B or the arrow keys), then Continue; after the last pair the answer is the id chosen of
// each pair, in the order shown, with one playback record over all its pairs. Registered in
// TASK_KINDS (tasks.js) by loading this file.
"use strict";

Object.assign(UI.en, {
  fc_pair: "Pair {i} of {n}", fc_choose: "Choose {x}", fc_chosen: "Chosen: {x}",
  fc_hint: "Choose A or B (click it, or press the key A or B), then Continue.", fc_hint_touch: "Tap A or B, then Continue.",
  fc_left: "left", fc_right: "right", fc_top: "top", fc_bottom: "bottom",
});
Object.assign(UI.fr, {
  fc_pair: "Paire {i} sur {n}", fc_choose: "Choisir {x}", fc_chosen: "Choisi : {x}",
  fc_hint: "Choisissez A ou B (cliquez dessus, ou appuyez sur la touche A ou B), puis Continuer.", fc_hint_touch: "Touchez A ou B, puis Continuer.",
  fc_left: "à gauche", fc_right: "à droite", fc_top: "en haut", fc_bottom: "en bas",
});

// Its look, kept with the kind (the chosen item: a thick accent border and a tick).
document.head.appendChild(el("style", { text: `
.fc-counter { color: var(--muted); margin: 0 0 .5rem; }
.fc-pair { display: flex; gap: 16px; justify-content: center; align-items: flex-start; margin: .5rem 0 1rem; }
.fc-pair.stacked { flex-direction: column; align-items: center; }
.fc-option { -webkit-tap-highlight-color: transparent; user-select: none; display: flex; flex-direction: column; align-items: center; gap: .4rem; padding: 8px; background: #fff; border: 3px solid #bbb; border-radius: .4rem; cursor: pointer; color: var(--fg); font: inherit; }
.fc-option:hover { border-color: var(--accent); }
.fc-option.chosen { border-color: var(--select); box-shadow: 0 0 0 3px var(--select); }
.fc-label::after { content: " ✓"; color: var(--select); font-weight: 700; visibility: hidden; }
.fc-option.chosen .fc-label::after { visibility: visible; }
.fc-media { line-height: 0; }
.fc-media video, .fc-media img { display: block; max-width: none; pointer-events: none; }
.fc-label { font-size: 1rem; }
.fc-label b { font-size: 1.2rem; }
` }));

async function renderForcedChoice(root, task, ctx) {
  const lang = ctx.lang, pairs = task.pairs, n = pairs.length;
  const byId = new Map(task.items.map((item) => [item.id, item]));
  const draft = ctx.draft && Array.isArray(ctx.draft.choices) ? ctx.draft : null;
  const choices = draft ? draft.choices.slice(0, n) : [];
  let index = Math.min(choices.length, n - 1);
  const counter = el("p", { class: "fc-counter", role: "status" });
  const stage = el("div", { class: "fc-pair", role: "group" });
  const touch = matchMedia("(pointer: coarse)").matches;  // no keys to press on a phone
  const cont = actionsBar(lang, t(lang, touch ? "fc_hint_touch" : "fc_hint"));
  const notice = layoutNotice(ctx);
  root.append(...[el("p", { class: "prompt criterion", text: task.prompt }), practiceNote(task, lang), counter, notice.box, stage, cont.bar].filter(Boolean));
  let options = [], chosen = null, w = 0, stacked = false;

  const layout = () => {
    const avail = display.available(), problem = display.viewportProblem(lang);
    stacked = 2 * (w + 24) + 16 > avail;
    const tooSmall = w + 24 > avail || problem;
    stage.classList.toggle("stacked", stacked);
    stage.hidden = !!tooSmall;
    notice.show(tooSmall ? (problem || t(lang, "too_small", { need: Math.ceil(w + 24), have: Math.floor(avail) })) : "");
    ctx.layout = tooSmall ? "too_small" : stacked ? "stacked" : "side_by_side";
    root.dataset.layout = ctx.layout;
    options.forEach((o, k) => { o.side.textContent = `(${t(lang, stacked ? (k ? "fc_bottom" : "fc_top") : (k ? "fc_right" : "fc_left"))})`; });
    // Two cards of one size, so that neither looks favoured.
    options.forEach((o) => { o.button.style.minWidth = ""; });
    const widest = Math.max(...options.map((o) => o.button.getBoundingClientRect().width));
    options.forEach((o) => { o.button.style.minWidth = `${Math.ceil(widest)}px`; });
  };

  const choose = (k) => {
    chosen = k;
    options.forEach((o, j) => { o.button.setAttribute("aria-pressed", String(j === k)); o.button.classList.toggle("chosen", j === k); });
    cont.set(true);
    ctx.announce(t(lang, "fc_chosen", { x: letter(k) }));
    ctx.log("choose", options[k].button, letter(k));
  };

  async function showPair() {
    if (ctx.clock) ctx.clock.stop();
    counter.textContent = t(lang, "fc_pair", { i: index + 1, n });
    stage.setAttribute("aria-label", counter.textContent);
    const media = pairs[index].map((id) => ({ item: byId.get(id), m: mediaFor(byId.get(id), ctx) }));
    options = media.map(({ item, m }, k) => {
      const side = el("span", { class: "fc-side" });
      const button = el("button", { type: "button", class: "fc-option", "data-id": item.id, "aria-pressed": "false" },
        el("span", { class: "fc-media" }, m),
        el("span", { class: "fc-label" }, el("b", { text: letter(k) }), " ", side, " · ", t(lang, "fc_choose", { x: letter(k) })));
      button.addEventListener("click", () => choose(k));
      return { button, side, m, item };
    });
    stage.replaceChildren(...options.map((o) => o.button));
    chosen = null;
    cont.set(false);
    root.classList.add("preparing");
    const videos = media.filter(({ m }) => m.tagName === "VIDEO").map(({ m }) => m);
    try {
      await Promise.all([videosReady(videos), ...media.filter(({ m }) => m.tagName === "IMG").map(({ m }) => decoded(m))]);
    } catch (_) {
      return ctx.loadFailed();
    }
    w = 0;
    for (const { m, item } of media) {
      const mw = m.videoWidth || m.naturalWidth || item.width, mh = m.videoHeight || m.naturalHeight || item.height;
      display.size(m, mw, mh);
      w = Math.max(w, display.css(mw, mh)[0]);
    }
    layout();
    root.classList.remove("preparing");
    if (videos.length) {
      // One clock for the whole task, so that its playback record covers every pair.
      if (ctx.clock) ctx.clock.follow(videos);
      else ctx.clock = new SyncedLoops(videos, media[0].item.fps);
      ctx.clock.start();
    }
  }

  document.addEventListener("keydown", (e) => {
    if (!root.isConnected || e.target.tagName === "INPUT" || e.target.tagName === "TEXTAREA") return;
    const k = { a: 0, b: 1, ArrowLeft: 0, ArrowRight: 1, ArrowUp: 0, ArrowDown: 1 }[e.key.length === 1 ? e.key.toLowerCase() : e.key];
    if (k === undefined || !options.length || (e.key.startsWith("Arrow") && !stage.contains(document.activeElement))) return;
    e.preventDefault();
    choose(k);
    options[k].button.focus();
  });
  cont.button.addEventListener("click", async () => {
    if (chosen === null) return;
    choices[index] = pairs[index][chosen];
    ctx.save({ choices: choices.slice(0, index + 1) });
    if (index + 1 < n) { index++; await showPair(); options[0].button.focus(); return; }
    ctx.done({ choices: choices.slice(0, n) });
  });
  ctx.onResize(layout);
  await showPair();
  ctx.started();
}

TASK_KINDS.forced_choice = renderForcedChoice;
