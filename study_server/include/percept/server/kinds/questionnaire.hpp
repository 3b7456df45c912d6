#pragma once
// The own fields of the questionnaire kind (kinds/questionnaire.cpp), in Task::spec.
#include <string>
#include <vector>

#include "percept/server/study.hpp"

namespace percept::server {

struct Question {
  std::string id;
  std::string kind;  // choice, text
  LocalText label;
  struct Option {
    std::string value;  // what the export stores
    LocalText label;    // what the participant reads
  };
  std::vector<Option> options;  // choice
  bool required = false;
};

struct QuestionnaireSpec {
  std::vector<Question> questions;
};

}  // namespace percept::server
