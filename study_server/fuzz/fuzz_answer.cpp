// libFuzzer target for the request validation: any bytes as the body of POST /api/answer,
// parsed (with the page's reports) and then checked against each task kind, and as the body of
// POST /api/session. Only RequestError may come out; anything else (a crash, another exception,
// a sanitizer report) is a bug.
//   cmake -DCMAKE_CXX_COMPILER=clang++ -DPERCEPT_BUILD_FUZZERS=ON ...; ./percept_fuzz_answer
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "percept/server/kinds/criteria_form.hpp"
#include "percept/server/kinds/questionnaire.hpp"
#include "percept/server/kinds/ranking.hpp"
#include "percept/server/validation.hpp"

namespace {

// A task of each kind with its own fields set (the forced choice's pairs come from its parse:
// without them it checks against an empty list of pairs).
percept::server::Task make_task(const percept::server::TaskKind* kind) {
  using namespace percept::server;
  Task t;
  t.id = "S1";
  t.kind = kind;
  t.items = {"a", "b", "c", "d", "e", "f"};
  if (kind->ranks_items()) t.spec = RankingSpec{.max_per_column = 3};
  if (kind->name() == "criteria_form")
    t.spec = CriteriaFormSpec{.criteria = {"contrast", "sharpness", "scale"}};
  if (kind->name() == "questionnaire")
    t.spec = QuestionnaireSpec{{{"confidence", "choice", {}, {{"low", {}}, {"high", {}}}, true},
                                {"comments", "text", {}, {}, false}}};
  return t;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace percept::server;
  static const std::vector<Task> tasks = [] {
    std::vector<Task> out;
    for (const TaskKind* kind : task_kinds()) out.push_back(make_task(kind));
    return out;
  }();
  try {
    const AnswerRequest r =
        parse_answer_request(std::string_view(reinterpret_cast<const char*>(data), size));
    for (const auto& task : tasks) {
      try {
        validate_payload(task, r.payload, task.items);
      } catch (const RequestError&) {
      }
    }
  } catch (const RequestError&) {
  }
  try {
    parse_session_request(std::string_view(reinterpret_cast<const char*>(data), size));
  } catch (const RequestError&) {
  }
  return 0;
}
