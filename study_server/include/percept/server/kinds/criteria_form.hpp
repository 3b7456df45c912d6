#pragma once
// The own fields of the criteria_form kind (kinds/criteria_form.cpp), in Task::spec; its
// Task::items are those of the ranking task it follows.
#include <string>
#include <vector>

namespace percept::server {

// Every member has an initializer, so that a designated initializer may name only some.
struct CriteriaFormSpec {
  std::string criteria_for{};           // the ranking task whose items it asks about
  std::vector<std::string> criteria{};  // the check boxes
};

}  // namespace percept::server
