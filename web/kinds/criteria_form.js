// criteria_form: per item of a ranking, the criteria used (check boxes) and a free text.
// Registered in TASK_KINDS (tasks.js) by loading this file.
"use strict";

function renderCriteriaForm(root, task, ctx) {
  const lang = ctx.lang;
  const form = el("form", { class: "criteria" });
  task.items.forEach((item, i) => {
    const fs = el("fieldset", { "data-id": item.id }, el("legend", { text: itemName(t(lang, "pair"), i) }),
      el("img", { src: ctx.urls.get(item.files.pair) || "", alt: "", class: "criteria-pair" }));
    const group = el("div", { class: "checks", role: "group", "aria-label": t(lang, "criterion_group") });
    for (const c of task.criteria) {
      const id = `c-${i}-${c}`;
      group.appendChild(el("label", { for: id }, el("input", { type: "checkbox", id, name: c }), " " + t(lang, c)));
    }
    fs.appendChild(group);
    const tid = `c-${i}-text`;
    fs.appendChild(el("label", { for: tid, text: t(lang, "other") }));
    fs.appendChild(el("input", { type: "text", id: tid, name: "text", maxlength: "2000" }));
    form.appendChild(fs);
  });
  const button = el("button", { class: "primary", id: "continue", type: "submit", text: t(lang, "continue") });
  form.appendChild(button);
  form.addEventListener("submit", (e) => {
    e.preventDefault();
    const criteria = {};
    for (const fs of form.querySelectorAll("fieldset")) {
      const entry = {};
      for (const c of task.criteria) entry[c] = fs.querySelector(`input[name="${c}"]`).checked;
      entry.text = fs.querySelector('input[name="text"]').value;
      criteria[fs.dataset.id] = entry;
    }
    ctx.done({ criteria });
  });
  root.append(el("p", { class: "prompt", text: task.prompt || t(lang, "criteria_hint") }), form);
  ctx.started();
}

TASK_KINDS.criteria_form = renderCriteriaForm;
