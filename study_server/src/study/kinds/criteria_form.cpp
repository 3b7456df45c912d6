// criteria_form: after a ranking, per item the check boxes of the criteria the participant
// used, and a free text. Its study.json keys: criteria_for (a ranking task before it), criteria.
#include "percept/server/kinds/criteria_form.hpp"
#include "kind_support.hpp"
#include "percept/server/store.hpp"

namespace percept::server::kinds {
namespace {

class CriteriaFormKind : public TaskKind {
 public:
  std::string_view name() const override { return "criteria_form"; }
  std::string_view answer_key() const override { return "criteria"; }

  void parse(config::Node& t, Task& task, const Study& study) const override {
    CriteriaFormSpec spec;
    spec.criteria_for = t.string("criteria_for");
    spec.criteria = read_strings(t, "criteria");
    const Task* ranked = study.find_task(spec.criteria_for);
    if (!ranked || !ranked->is_ranking())
      t.fail_at("criteria_for", "must name a ranking task defined before it");
    task.items = ranked->items;
    task.spec = std::move(spec);
  }

  // The items in the order the participant ranked them in (assigned before the other kinds).
  nlohmann::json assign(const Task& task, const nlohmann::json& orders,
                        std::mt19937_64&) const override {
    const std::string& ranked = spec_of<CriteriaFormSpec>(task).criteria_for;
    return orders.contains(ranked) ? orders[ranked] : nlohmann::json(task.items);
  }

  void page(const Task& task, const nlohmann::json& order, const PageContext& ctx,
            nlohmann::json& t) const override {
    nlohmann::json list = nlohmann::json::array();
    for (const auto& id : order.is_array() ? id_list(order) : task.items)
      list.push_back(ctx.item_json(id));
    t["items"] = list;
    t["criteria"] = spec_of<CriteriaFormSpec>(task).criteria;
  }

  nlohmann::json check(const Task& task, const nlohmann::json&,
                       const nlohmann::json& criteria) const override {
    if (!criteria.is_object()) bad("'criteria' must be an object keyed by item id");
    nlohmann::json out = nlohmann::json::object();
    for (const auto& item : task.items) {
      if (!criteria.contains(item)) invalid("criteria are missing for item '" + item + "'");
      const auto& entry = criteria.at(item);
      if (!entry.is_object()) bad("the criteria of '" + item + "' must be an object");
      nlohmann::json e = nlohmann::json::object();
      for (const auto& c : spec_of<CriteriaFormSpec>(task).criteria) {
        const auto it = entry.find(c);
        if (it == entry.end()) {
          e[c] = false;
        } else if (!it->is_boolean()) {
          bad("criterion '" + c + "' of '" + item + "' must be true or false");
        } else {
          e[c] = it->get<bool>();
        }
      }
      e["text"] = entry.contains("text") ? checked_text(entry.at("text"), "the free text") : "";
      for (auto it = entry.begin(); it != entry.end(); ++it)
        if (it.key() != "text" && !e.contains(it.key()))
          invalid(cat({"'", it.key().substr(0, 64), "' is not a criterion of this task"}));
      out[item] = std::move(e);
    }
    if (criteria.size() != task.items.size())
      invalid("'criteria' names items that are not in this task");
    return out;
  }

  nlohmann::json unblind(const nlohmann::json& canonical,
                         const std::function<std::string(const std::string&, const std::string&)>&
                             real) const override {
    nlohmann::json out = nlohmann::json::object();
    for (auto it = canonical.begin(); it != canonical.end(); ++it)
      out[real(it.key(), "item")] = it.value();
    return out;
  }

  // A form, and its answers under "criteria" keyed by item.
  void export_json(const StoredTrial& t, formats::responses::Trial common,
                   ExportLists& lists) const override {
    lists.forms.push_back(std::move(common));
    for (auto it = t.answer.begin(); it != t.answer.end(); ++it)
      lists.criteria[it.key()] = it.value();
  }

  // One row per item and check box (and its free text), empty ranking columns.
  void csv_rows(const StoredTrial& t,
                const std::function<void(const CsvRow&)>& row) const override {
    for (auto it = t.answer.begin(); it != t.answer.end(); ++it) {
      if (it.value().is_object()) {
        for (auto f = it.value().begin(); f != it.value().end(); ++f)
          row({it.key(), "", "", "criteria", f.key(), json_cell(f.value())});
      } else {
        row({"", "", "", "criteria", it.key(), json_cell(it.value())});
      }
    }
  }
};

}  // namespace

const TaskKind& criteria_form_kind() {
  static const CriteriaFormKind kind;
  return kind;
}

}  // namespace percept::server::kinds
