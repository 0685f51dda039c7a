#pragma once
// The value of a SetKnowledge request, read as `airet kb set` reads its VALUE: a resource for an
// object property (or a known name), else a literal typed by the property's xsd range, else a
// number, a boolean or a string. (The command line's copy lives in src/app; one shared function
// in the knowledge room would serve both.)
#include <string>

#include "airet/knowledge/knowledge_base.hpp"

namespace airet::ros {

knowledge::Value parse_value(const knowledge::KnowledgeBase& kb, knowledge::TermId property,
                             const std::string& text);

}  // namespace airet::ros
