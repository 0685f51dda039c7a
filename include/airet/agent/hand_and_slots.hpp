#pragma once
// Keeps the knowledge's picture of the hands and the slots true after each pick and place:
// `arm airet:holds product | airet:NothingHeld` and `slot airet:occupiedBy product`, written
// through the knowledge room's update API (journalled when the knowledge base has a journal,
// noticed by the reasoner through its change notifications). Each call returns one readable line
// per fact it changed, for the mission's story.
#include <string>
#include <string_view>
#include <vector>

#include "airet/knowledge/knowledge_base.hpp"

namespace airet::agent {

class HandAndSlots {
 public:
  explicit HandAndSlots(knowledge::KnowledgeBase& kb);

  // A pick succeeded: the hand holds the product, the slot it stood in is free.
  std::vector<std::string> picked(std::string_view arm, std::string_view product);
  // A place succeeded: the hand is empty and the product stands in `target` (a slot, or the
  // first free slot of a place that it fits on every dimension: the simulator's place rule).
  std::vector<std::string> placed(std::string_view arm, std::string_view product,
                                  std::string_view target);
  // A place dropped the product: the hand is empty and the product lies in the slot it was put
  // into (occupying it).
  std::vector<std::string> dropped_while_placing(std::string_view arm, std::string_view product,
                                                 std::string_view target);
  // The hand is known empty (a place found nothing in it).
  std::vector<std::string> hand_empty(std::string_view arm);
  // The hand is not free although the knowledge did not say it held anything: whatever the
  // knowledge said (NothingHeld) is withdrawn, so it no longer claims an empty hand.
  std::vector<std::string> hand_not_free(std::string_view arm);

  // The slot `placed` would choose (empty when none is known): a slot named directly, else the
  // first free slot of the place that the product fits.
  std::string slot_for(std::string_view product, std::string_view target) const;

 private:
  std::vector<std::string> set_holding(knowledge::TermId arm, knowledge::TermId what);
  std::vector<std::string> occupy(knowledge::TermId slot, knowledge::TermId product);
  knowledge::TermId choose_slot(knowledge::TermId product, knowledge::TermId target) const;
  std::string name(knowledge::TermId id) const;

  knowledge::KnowledgeBase& kb_;
  knowledge::TermId holds_, nothing_held_, has_slot_, occupied_by_, slot_class_;
  knowledge::TermId width_, height_, depth_;
};

}  // namespace airet::agent
