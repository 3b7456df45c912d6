// questionnaire: questions of choice (one option) or free text. Its study.json key: questions.
#include <set>

#include "kind_support.hpp"
#include "percept/server/kinds/questionnaire.hpp"
#include "percept/server/store.hpp"

namespace percept::server::kinds {
namespace {

Question read_question(config::Node q, const std::vector<std::string>& languages) {
  Question out;
  out.id = q.string("id");
  out.kind = q.one_of("kind", {"choice", "text"});
  out.label = read_text(q.object("label"), languages);
  if (out.kind == "choice") {
    // {"value": "low", "label": {"en": "low", "fr": "faible"}}; a plain string (the value as
    // its own label) only in a study of one language: every text exists in every language.
    std::set<std::string> values;
    for (auto o : q.array("options")) {
      Question::Option option;
      if (o.json().is_string()) {
        if (languages.size() > 1)
          o.fail(
              "an option of a study in several languages needs {\"value\": …, \"label\": {one "
              "text per language}}");
        option.value = o.as_string();
        option.label[languages.front()] = option.value;
      } else {
        option.value = o.string("value");
        option.label = read_text(o.object("label"), languages);
        o.finish();
      }
      if (!values.insert(option.value).second) o.fail("duplicate option '" + option.value + "'");
      out.options.push_back(option);
    }
    if (out.options.empty()) q.fail_at("options", "a choice needs at least one option");
  }
  out.required = q.boolean("required", false);
  q.finish();
  return out;
}

class QuestionnaireKind : public TaskKind {
 public:
  std::string_view name() const override { return "questionnaire"; }
  std::string_view answer_key() const override { return "answers"; }

  void parse(config::Node& t, Task& task, const Study& study) const override {
    QuestionnaireSpec spec;
    for (auto q : t.array("questions")) spec.questions.push_back(read_question(q, study.languages));
    task.spec = std::move(spec);
  }

  void page(const Task& task, const nlohmann::json&, const PageContext& ctx,
            nlohmann::json& t) const override {
    nlohmann::json qs = nlohmann::json::array();
    for (const auto& q : spec_of<QuestionnaireSpec>(task).questions) {
      nlohmann::json options = nlohmann::json::array();
      for (const auto& o : q.options)
        options.push_back({{"value", o.value}, {"label", text_in(o.label, ctx.language)}});
      qs.push_back({{"id", q.id},
                    {"kind", q.kind},
                    {"label", text_in(q.label, ctx.language)},
                    {"options", options},
                    {"required", q.required}});
    }
    t["questions"] = qs;
  }

  nlohmann::json check(const Task& task, const nlohmann::json&,
                       const nlohmann::json& answers) const override {
    if (!answers.is_object()) bad("'answers' must be an object keyed by question id");
    nlohmann::json out = nlohmann::json::object();
    std::size_t known = 0;
    for (const auto& q : spec_of<QuestionnaireSpec>(task).questions) {
      const auto it = answers.find(q.id);
      if (it == answers.end() || (it->is_string() && it->get<std::string>().empty())) {
        if (q.required) invalid("question '" + q.id + "' needs an answer");
        if (it != answers.end()) ++known;
        continue;
      }
      ++known;
      const std::string value = checked_text(*it, "the answer to '" + q.id + "'");
      if (q.kind == "choice") {
        bool ok = false;
        for (const auto& o : q.options) ok = ok || o.value == value;
        if (!ok) invalid(cat({"'", value.substr(0, 64), "' is not an option of '", q.id, "'"}));
      }
      out[q.id] = value;
    }
    if (known != answers.size()) invalid("'answers' holds unknown question ids");
    return out;
  }

  nlohmann::json unblind(
      const nlohmann::json& canonical,
      const std::function<std::string(const std::string&, const std::string&)>&) const override {
    return canonical;
  }

  // A form, and its answers under "questionnaire" keyed by question.
  void export_json(const StoredTrial& t, formats::responses::Trial common,
                   ExportLists& lists) const override {
    lists.forms.push_back(std::move(common));
    for (auto it = t.answer.begin(); it != t.answer.end(); ++it)
      lists.questionnaire[it.key()] = it.value();
  }

  // One row per answered question, empty item and ranking columns.
  void csv_rows(const StoredTrial& t,
                const std::function<void(const CsvRow&)>& row) const override {
    for (auto it = t.answer.begin(); it != t.answer.end(); ++it)
      row({"", "", "", "questionnaire", it.key(), json_cell(it.value())});
  }
};

}  // namespace

const TaskKind& questionnaire_kind() {
  static const QuestionnaireKind kind;
  return kind;
}

}  // namespace percept::server::kinds
