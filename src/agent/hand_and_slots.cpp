#include "airet/agent/hand_and_slots.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "airet/knowledge/vocabulary.hpp"

namespace airet::agent {

using knowledge::kNoTerm;
using knowledge::TermId;
using knowledge::Value;

namespace {

TermId airet_term(knowledge::KnowledgeBase& kb, std::string_view local) {
  std::string iri(knowledge::vocab::airet);
  iri += local;
  return kb.iri(iri);
}

}  // namespace

HandAndSlots::HandAndSlots(knowledge::KnowledgeBase& kb)
    : kb_(kb),
      holds_(airet_term(kb, "holds")),
      nothing_held_(airet_term(kb, "NothingHeld")),
      has_slot_(airet_term(kb, "hasSlot")),
      occupied_by_(airet_term(kb, "occupiedBy")),
      slot_class_(airet_term(kb, "Slot")),
      width_(airet_term(kb, "width")),
      height_(airet_term(kb, "height")),
      depth_(airet_term(kb, "depth")) {}

std::string HandAndSlots::name(TermId id) const {
  return std::string(kb_.local_name(id));
}

std::vector<std::string> HandAndSlots::set_holding(TermId arm, TermId what) {
  const auto now = kb_.objects(arm, holds_);
  if (now.size() == 1 && now.front() == what) return {};
  kb_.set(arm, holds_, Value::resource(what));
  return {fmt::format("{} holds {}", name(arm), name(what))};
}

std::vector<std::string> HandAndSlots::occupy(TermId slot, TermId product) {
  std::vector<std::string> changes;
  // A product stands in one slot: any other slot the knowledge had it in is free now.
  const auto before = kb_.subjects(occupied_by_, product);
  const std::vector<TermId> others(before.begin(), before.end());
  for (TermId other : others) {
    if (other == slot) continue;
    if (kb_.remove(other, occupied_by_, Value::resource(product)))
      changes.push_back(fmt::format("{} free", name(other)));
  }
  if (slot == kNoTerm) return changes;
  const auto now = kb_.objects(slot, occupied_by_);
  if (now.size() == 1 && now.front() == product) return changes;
  kb_.set(slot, occupied_by_, Value::resource(product));
  changes.push_back(fmt::format("{} occupied by {}", name(slot), name(product)));
  return changes;
}

TermId HandAndSlots::choose_slot(TermId product, TermId target) const {
  if (target == kNoTerm) return kNoTerm;
  if (kb_.is_instance_of(target, slot_class_)) return target;
  const auto slots = kb_.objects(target, has_slot_);
  const auto fits = [&](TermId slot) {
    for (TermId dimension : {width_, height_, depth_}) {
      const auto size = kb_.number(product, dimension);
      const auto room = kb_.number(slot, dimension);
      if (size && room && *size > *room) return false;
    }
    return true;
  };
  for (TermId slot : slots)
    if (kb_.objects(slot, occupied_by_).empty() && fits(slot)) return slot;
  return kNoTerm;
}

std::string HandAndSlots::slot_for(std::string_view product, std::string_view target) const {
  const TermId slot = choose_slot(kb_.resolve(product), kb_.resolve(target));
  return slot == kNoTerm ? std::string() : name(slot);
}

std::vector<std::string> HandAndSlots::picked(std::string_view arm, std::string_view product) {
  const TermId a = kb_.require(arm);
  const TermId p = kb_.require(product);
  auto changes = occupy(kNoTerm, p);  // its slot is free
  auto held = set_holding(a, p);
  changes.insert(changes.end(), held.begin(), held.end());
  return changes;
}

std::vector<std::string> HandAndSlots::placed(std::string_view arm, std::string_view product,
                                              std::string_view target) {
  const TermId a = kb_.require(arm);
  const TermId p = kb_.require(product);
  const TermId slot = choose_slot(p, kb_.resolve(target));
  auto changes = set_holding(a, nothing_held_);
  auto stood = occupy(slot, p);
  changes.insert(changes.end(), stood.begin(), stood.end());
  return changes;
}

std::vector<std::string> HandAndSlots::dropped_while_placing(std::string_view arm,
                                                             std::string_view product,
                                                             std::string_view target) {
  return placed(arm, product, target);  // the same facts: the hand is empty, the slot taken
}

std::vector<std::string> HandAndSlots::hand_empty(std::string_view arm) {
  return set_holding(kb_.require(arm), nothing_held_);
}

std::vector<std::string> HandAndSlots::hand_not_free(std::string_view arm) {
  const TermId a = kb_.require(arm);
  if (!kb_.remove(a, holds_, Value::resource(nothing_held_))) return {};
  return {fmt::format("{} holds something unknown (not NothingHeld)", name(a))};
}

}  // namespace airet::agent
