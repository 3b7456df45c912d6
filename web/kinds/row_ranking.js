// row_ranking (chapter 11), shown by the page. Registered in TASK_KINDS (tasks.js) by loading this file.
"use strict";

// Chapter 11: two rows of as many slots as items; the bottom row, left to right, is the ranking.
async function renderRowRanking(root, task, ctx) {
  const lang = ctx.lang, n = task.items.length;
  const rows = { top: [], bottom: [] }, rowEls = {};
  for (const row of ["top", "bottom"]) {
    rowEls[row] = el("div", { class: `row row-${row}`, role: "group", "aria-label": t(lang, row) });
    for (let i = 0; i < n; i++) {
      const name = row === "bottom" ? `${t(lang, "bottom")}, ${t(lang, "position")} ${i + 1} ${t(lang, "of")} ${n}` : `${t(lang, "top")}, ${t(lang, "slot")} ${i + 1}`;
      const slot = el("div", { class: "slot", "data-row": row, "data-index": String(i) }, el("div", { class: "drop" }));
      if (row === "bottom") slot.prepend(el("span", { class: "slot-number", "aria-hidden": "true", text: String(i + 1) }));
      const c = { el: slot, capacity: 1, name, id: `${row}:${i + 1}` };
      rows[row].push(c); rowEls[row].appendChild(slot);
    }
  }
  const step = (c, key) => {
    const row = rows.top.includes(c) ? "top" : "bottom", i = rows[row].indexOf(c);
    if (key === "ArrowLeft") return rows[row][i - 1] || null;
    if (key === "ArrowRight") return rows[row][i + 1] || null;
    if (key === "ArrowUp") return row === "bottom" ? rows.top[i] : null;
    if (key === "ArrowDown") return row === "top" ? rows.bottom[i] : null;
    return null;
  };
  const cont = actionsBar(lang, t(lang, "needsrow"));
  const board = new Board([...rows.top, ...rows.bottom], { onChange: changed, announce: ctx.announce, fullMessage: t(lang, "full"), placeLabel: t(lang, "place_here"), step, log: ctx.log });
  board.selectedMessage = t(lang, "selected");
  const byId = new Map(), videos = [], media = [];
  task.items.forEach((item, i) => {
    const m = mediaFor(item, ctx);
    media.push({ m, item });
    if (m.tagName === "VIDEO") videos.push(m);
    const node = el("div", { class: "stimulus", "data-id": item.id, "aria-label": itemName(t(lang, "stimulus"), i) }, m, el("span", { class: "tag", "aria-hidden": "true", text: letter(i) }));
    byId.set(item.id, node);
    rows.top[i].el.querySelector(".drop").appendChild(node);
    board.attach(node);
  });
  if (ctx.draft && ctx.draft.slots) {
    for (const [row, ids] of Object.entries(ctx.draft.slots)) ids.forEach((id, i) => { if (id && byId.has(id) && rows[row] && rows[row][i]) rows[row][i].el.querySelector(".drop").appendChild(byId.get(id)); });
  }
  const bottomIds = () => rows.bottom.map((c) => { const it = board.items(c)[0]; return it ? it.dataset.id : null; });
  function changed() {
    const slots = {};
    for (const row of ["top", "bottom"]) slots[row] = rows[row].map((c) => { const it = board.items(c)[0]; return it ? it.dataset.id : null; });
    ctx.save({ slots });
    cont.set(bottomIds().every((id) => id));
  }
  const notice = layoutNotice(ctx);
  const stage = el("div", { class: "scroller rows" }, el("div", { class: "rows-inner" }, el("p", { class: "row-caption", text: t(lang, "top") }), rowEls.top, el("p", { class: "row-caption", text: t(lang, "bottom") }), axisEnds(task, n), rowEls.bottom));
  root.append(...[el("p", { class: "prompt criterion", text: task.prompt }), practiceNote(task, lang), examplesBlock(task, ctx), notice.box, stage, cont.bar].filter(Boolean));
  root.classList.add("preparing");  // hidden until every stimulus can be shown
  cont.set(false);

  // Intrinsic sizes first (the bytes are in memory), then the layout, then the clock.
  try {
    await Promise.all([videosReady(videos), ...media.filter(({ m }) => m.tagName === "IMG").map(({ m }) => decoded(m))]);
  } catch (_) {
    return ctx.loadFailed();
  }
  let w = 0, h = 0;
  for (const { m, item } of media) {
    const mw = m.videoWidth || m.naturalWidth || item.width, mh = m.videoHeight || m.naturalHeight || item.height;
    display.size(m, mw, mh);
    w = Math.max(w, display.css(mw, mh)[0]); h = Math.max(h, display.css(mw, mh)[1]);
  }
  stage.style.setProperty("--item-w", `${w}px`);
  stage.style.setProperty("--item-h", `${h}px`);
  stage.style.setProperty("--n", String(n));
  const layout = () => {
    const need = n * (w + 14) + (n - 1) * 8, avail = display.available();
    const tooSmall = w + 14 > avail || display.viewportProblem(lang);
    ctx.layout = tooSmall ? "too_small" : need <= avail ? "rows" : "scroll";
    stage.classList.toggle("is-scrolling", ctx.layout === "scroll");
    stage.hidden = !!tooSmall;
    notice.show(tooSmall ? (display.viewportProblem(lang) || t(lang, "too_small", { need: Math.ceil(w + 14), have: Math.floor(avail) })) : ctx.layout === "scroll" ? t(lang, "narrow") : "");
    root.dataset.layout = ctx.layout;
  };
  layout();
  root.classList.remove("preparing");
  ctx.onResize(layout);
  ctx.started();  // the task's time starts when it can be seen
  if (videos.length) {
    ctx.clock = new SyncedLoops(videos, task.items[0].fps);
    ctx.clock.start();
  }
  changed();
  cont.button.addEventListener("click", () => ctx.done({ ranking: bottomIds().map((id) => [id]) }));
}

TASK_KINDS.row_ranking = renderRowRanking;
