#include "percept/server/assignment.hpp"

#include <algorithm>
#include <random>

#include "percept/server/study.hpp"

namespace percept::server {

AssignmentPolicy balanced_assignment(const Study& study, std::int64_t max_participants) {
  return [&study, max_participants](const BalanceCounts& counts) -> std::optional<Assignment> {
    if (max_participants > 0 && counts.total() >= max_participants) return std::nullopt;
    const Condition* chosen = nullptr;
    std::int64_t best = 0;
    for (const auto& c : study.conditions) {
      const auto it = counts.per_condition.find(c.id);
      const std::int64_t n = it != counts.per_condition.end() ? it->second : 0;
      if (!chosen || n < best) chosen = &c, best = n;
    }
    std::random_device entropy;
    std::mt19937_64 rng((static_cast<std::uint64_t>(entropy()) << 32) ^ entropy());
    nlohmann::json item_orders = nlohmann::json::object();
    // The ranking kinds first, so that another kind may follow a ranking's order.
    for (const bool rankings : {true, false})
      for (const auto& id : chosen->tasks) {
        const Task& task = study.task(id);
        if (task.is_ranking() != rankings) continue;
        nlohmann::json order = task.kind->assign(task, item_orders, rng);
        if (!order.is_null()) item_orders[id] = std::move(order);
      }
    return Assignment{
        chosen->id,
        {{"condition", chosen->id}, {"task_order", chosen->tasks}, {"item_orders", item_orders}}};
  };
}

}  // namespace percept::server
