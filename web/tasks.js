// What the task kinds share (the renderers are web/kinds/*.js, in the table TASK_KINDS at the
// end). Each renderer draws the task into `root` from files already in memory
// (ctx.urls: stimulus URL → object URL, see preload.js) and calls ctx.done(payload) when the
// participant continues. ctx.draft restores an arrangement after a reload; ctx.save(draft)
// keeps it. Judged media carry the class "judged" and are drawn at the study's display scale.
"use strict";

// The Continue button and its hint, in a bar that stays at the bottom of the window.
function actionsBar(lang, hint) {
  const hintEl = el("p", { class: "hint", id: "continue-hint", text: hint });
  const button = el("button", { type: "button", class: "primary", id: "continue", disabled: "", "aria-describedby": "continue-hint", text: t(lang, "continue") });
  const bar = el("div", { class: "actions" }, hintEl, button);
  return { bar, button, hintEl, set(enabled) { button.disabled = !enabled; hintEl.hidden = enabled; } };
}

// The two ends of a ranking axis, in the study's words: one line with both ends above a
// horizontal axis; for a vertical axis, the first end above it and the last below it.
function endLabel(which, text, number, arrow) {
  return el("span", { class: `end end-${which}` }, ...(which === "first" ? [el("b", { text: number }), ` ${arrow} ${text}`] : [`${text} ${arrow} `, el("b", { text: number })]));
}
function axisEnds(task, n) {
  const ends = task.ends || { first: "", last: "" };
  return el("div", { class: "axis" }, endLabel("first", ends.first, "1", "←"), el("span", { class: "axis-line", "aria-hidden": "true" }), endLabel("last", ends.last, String(n), "→"));
}
function verticalEnds(task, n) {
  const ends = task.ends || { first: "", last: "" };
  return [el("div", { class: "axis vertical" }, endLabel("first", ends.first, "1", "·")), el("div", { class: "axis vertical" }, endLabel("last", ends.last, String(n), "·"))];
}

function practiceNote(task, lang) { return task.practice ? el("p", { class: "practice", text: t(lang, "practice") }) : null; }

function examplesBlock(task, ctx, open) {
  if (!task.examples || !task.examples.length) return null;
  const figs = task.examples.map((ex) => {
    const img = el("img", { src: ctx.urls.get(ex.image) || ex.image, alt: ex.caption, class: "native judged" });
    if (ex.width && ex.height) display.size(img, ex.width, ex.height);
    else img.addEventListener("load", () => display.size(img, img.naturalWidth, img.naturalHeight));
    return el("figure", { class: "example" }, img, el("figcaption", { text: ex.caption }));
  });
  const d = el("details", { class: "examples" }, el("summary", { text: t(ctx.lang, "examples") }), el("div", { class: "example-list" }, ...figs));
  if (open) d.open = true;
  return d;
}

// A notice above the task when the window forces a fallback layout, with full screen offered.
function layoutNotice(ctx) {
  const text = el("span");
  const box = el("div", { class: "notice", role: "status", hidden: "" }, text, display.fullscreenButton(ctx.lang, ctx.log));
  return { box, show(message) { text.textContent = message + " "; box.hidden = !message; } };
}

async function decoded(img) { try { await img.decode(); } catch (_) { /* shown as is */ } }

function mediaFor(item, ctx) {
  if (item.kind !== "video") {
    const img = el("img", { src: ctx.urls.get(item.files.image) || "", alt: "", draggable: "false", class: "judged" });
    return img;
  }
  const v = el("video", { muted: "", loop: "", playsinline: "", preload: "auto", disablepictureinpicture: "", class: "judged" });
  v.muted = true;
  v.src = ctx.urls.get(item.files[videoRole(item)]) || "";  // the file preload.js fetched
  return v;
}

// Resolves once every video can play (its bytes are already in memory: no time limit needed).
function videosReady(videos) {
  return Promise.all(videos.map((v) => new Promise((resolve, reject) => {
    if (v.readyState >= 3) return resolve();
    v.addEventListener("canplay", () => resolve(), { once: true });
    v.addEventListener("error", () => reject(new Error("video")), { once: true });
    v.load();
  })));
}

// The table of task kinds the page can show: type → renderer. Each kind is a file of web/kinds/
// that adds itself here; index.html loads them after this file, one line each.
const TASK_KINDS = {};
