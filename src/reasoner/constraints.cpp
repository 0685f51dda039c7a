// Hard constraints and component requirements: read from their individuals (knowledge, not C++)
// and evaluated on one candidate action. docs/reasoner.md §2-3.
#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "evaluate.hpp"
#include "util.hpp"

namespace airet::reasoner::detail {

using knowledge::kNoTerm;
using knowledge::KnowledgeError;

namespace {

std::string comparator_text(const Terms& t, TermId comparator) {
  if (comparator == t.at_most) return "at most";
  if (comparator == t.at_least) return "at least";
  if (comparator == t.less_than) return "less than";
  return "greater than";
}

bool compare(const Terms& t, TermId comparator, double value, double limit) {
  if (comparator == t.at_most) return value <= limit;
  if (comparator == t.at_least) return value >= limit;
  if (comparator == t.less_than) return value < limit;
  return value > limit;
}

bool is_role(const Terms& t, TermId role) {
  return role == t.object_role || role == t.gripper_role || role == t.arm_role ||
         role == t.target_role || role == t.robot_role || role == t.base_role;
}

// Values of a description property: annotation values (classes, properties) and object values.
std::vector<TermId> values_of(const knowledge::KnowledgeBase& kb, TermId id, TermId property) {
  std::vector<TermId> out = sorted_by_name(kb, kb.annotation_values(id, property));
  for (TermId v : kb.objects(id, property))
    if (!contains(out, v)) out.push_back(v);
  return out;
}

TermId one_value(const knowledge::KnowledgeBase& kb, TermId id, TermId property) {
  TermId value = kb.object(id, property);
  if (value == kNoTerm) {
    const auto values = kb.annotation_values(id, property);
    if (!values.empty()) value = values.front();
  }
  return value;
}

void require_role(const knowledge::KnowledgeBase& kb, const Terms& t, TermId id, TermId role) {
  if (!is_role(t, role))
    throw KnowledgeError(
        fmt::format("{}{} {}: unknown participant role {} (airet:ObjectRole, GripperRole, ArmRole, "
                    "TargetRole, RobotRole or BaseRole)",
                    where(kb, id), "constraint", kb.display(id), kb.display(role)));
}

}  // namespace

std::vector<Constraint> read_constraints(const knowledge::KnowledgeBase& kb, const Terms& t) {
  std::vector<Constraint> out;
  for (TermId id : sorted_by_name(kb, kb.instances_of(t.hard_constraint))) {
    Constraint c;
    c.id = id;
    c.name = local(kb, id);
    for (TermId type : kb.most_specific_types(id)) {
      if (kb.is_subclass_of(type, t.hard_constraint)) {
        c.kind = local(kb, type);
        break;
      }
    }
    auto one = [&](TermId property, const char* what) {
      const TermId value = one_value(kb, id, property);
      if (value == kNoTerm)
        throw KnowledgeError(fmt::format("{}hard constraint {} states no {} ({})", where(kb, id),
                                         kb.display(id), kb.display(property), what));
      return value;
    };
    c.applies_to = values_of(kb, id, t.applies_to_action_type);
    if (c.applies_to.empty())
      throw KnowledgeError(
          fmt::format("{}hard constraint {} states no {} (the action types it checks)",
                      where(kb, id), kb.display(id), kb.display(t.applies_to_action_type)));
    if (one_value(kb, id, t.member_role) != kNoTerm) {
      c.form = ConstraintForm::Membership;
      c.member_role = one(t.member_role, "whose values must be members");
      c.member_property = one(t.member_property, "the property whose values are checked");
      c.set_role = one_value(kb, id, t.set_role);
      c.set_property = one_value(kb, id, t.set_property);
      c.allowed = values_of(kb, id, t.allowed_value);
      c.absent_satisfied = one_value(kb, id, t.when_absent) == t.satisfied;
      if (c.set_role == kNoTerm && c.allowed.empty())
        throw KnowledgeError(fmt::format(
            "{}hard constraint {} states neither {} nor {} (the set its values must be in)",
            where(kb, id), kb.display(id), kb.display(t.set_role), kb.display(t.allowed_value)));
      require_role(kb, t, id, c.member_role);
      if (c.set_role != kNoTerm) require_role(kb, t, id, c.set_role);
    } else if (one_value(kb, id, t.slot_property) != kNoTerm) {
      c.form = ConstraintForm::FreeSlot;
      c.quantity_role = one(t.quantity_role, "whose dimensions must fit");
      c.limit_role = one(t.limit_role, "the place whose slots are searched");
      c.slot_property = one(t.slot_property, "place -> slot");
      c.occupancy_property = one(t.occupancy_property, "slot -> what occupies it");
      c.fit_dimensions = values_of(kb, id, t.fit_dimension);
      if (c.fit_dimensions.empty()) one(t.fit_dimension, "the dimensions compared");
      c.comparator = one(t.comparator, "airet:AtMost, AtLeast, LessThan or GreaterThan");
      require_role(kb, t, id, c.quantity_role);
      require_role(kb, t, id, c.limit_role);
    } else {
      c.quantity_role = one(t.quantity_role, "whose quantity is compared");
      c.quantity_properties = values_of(kb, id, t.quantity_property);
      if (c.quantity_properties.empty()) one(t.quantity_property, "the quantity compared");
      c.combination = one_value(kb, id, t.quantity_combination);
      if (c.quantity_properties.size() > 1 && c.combination != t.smallest_value &&
          c.combination != t.largest_value)
        throw KnowledgeError(fmt::format(
            "{}hard constraint {} compares {} quantities: it needs {} airet:SmallestValue or "
            "airet:LargestValue",
            where(kb, id), kb.display(id), c.quantity_properties.size(),
            kb.display(t.quantity_combination)));
      c.limit_role = one(t.limit_role, "whose limit it is compared with");
      c.limit_property = one(t.limit_property, "the limit");
      c.comparator = one(t.comparator, "airet:AtMost, AtLeast, LessThan or GreaterThan");
      require_role(kb, t, id, c.quantity_role);
      require_role(kb, t, id, c.limit_role);
    }
    if (c.form != ConstraintForm::Membership && c.comparator != t.at_most &&
        c.comparator != t.at_least && c.comparator != t.less_than && c.comparator != t.greater_than)
      throw KnowledgeError(fmt::format(
          "{}hard constraint {}: unknown comparator {} (airet:AtMost, AtLeast, LessThan or "
          "GreaterThan)",
          where(kb, id), kb.display(id), kb.display(c.comparator)));
    out.push_back(std::move(c));
  }
  return out;
}

std::vector<Requirement> read_requirements(const knowledge::KnowledgeBase& kb, const Terms& t) {
  std::vector<Requirement> out;
  for (TermId id : sorted_by_name(kb, kb.instances_of(t.component_requirement))) {
    Requirement r;
    r.id = id;
    r.name = local(kb, id);
    r.applies_to = values_of(kb, id, t.applies_to_action_type);
    r.component_class = one_value(kb, id, t.requires_component);
    r.within_role = one_value(kb, id, t.within_role);
    const char* lacking = r.applies_to.empty()           ? "airet:appliesToActionType"
                          : r.component_class == kNoTerm ? "airet:requiresComponent"
                          : r.within_role == kNoTerm     ? "airet:withinRole"
                                                         : nullptr;
    if (lacking)
      throw KnowledgeError(fmt::format("{}component requirement {} states no {}", where(kb, id),
                                       kb.display(id), lacking));
    if (r.within_role != t.arm_role && r.within_role != t.gripper_role &&
        r.within_role != t.robot_role && r.within_role != t.base_role)
      throw KnowledgeError(fmt::format(
          "{}component requirement {}: airet:withinRole must be airet:ArmRole, GripperRole, "
          "RobotRole or BaseRole, not {}",
          where(kb, id), kb.display(id), kb.display(r.within_role)));
    out.push_back(std::move(r));
  }
  return out;
}

TermId Participants::of(const Terms& t, TermId role) const {
  if (role == t.object_role) return object;
  if (role == t.gripper_role) return gripper;
  if (role == t.arm_role) return arm;
  if (role == t.target_role) return target;
  if (role == t.robot_role) return robot;
  if (role == t.base_role) return base;
  return kNoTerm;
}

namespace {

void not_decidable(const Context& c, const Constraint& k, TermId who, TermId lacking,
                   TermId property, Action& a, std::optional<double> value = std::nullopt,
                   std::optional<double> limit = std::nullopt) {
  a.decidable = false;
  a.violations.push_back(Violation{
      k.name, k.kind, local(c.kb, who), value, limit,
      fmt::format("not decidable: {} needs the {} of {}, which the knowledge base does not state",
                  k.name, c.kb.display(property), local(c.kb, lacking)),
      c.kb.display(property)});
}

// The quantity of a comparison: one property, or the smallest / largest of several (the face a
// vacuum cup seals on is the smaller of width and depth). nullopt + `lacking` when one is absent.
std::optional<double> quantity(const Context& c, const Constraint& k, TermId who, TermId& lacking) {
  std::optional<double> out;
  for (TermId p : k.quantity_properties) {
    const auto v = c.kb.number(who, p);
    if (!v || !std::isfinite(*v)) {  // NaN would silently lose every comparison: not decidable
      lacking = p;
      return std::nullopt;
    }
    if (!out || (k.combination == c.terms.largest_value ? *v > *out : *v < *out)) out = v;
  }
  return out;
}

std::string quantity_text(const Context& c, const Constraint& k) {
  if (k.quantity_properties.size() == 1) return local(c.kb, k.quantity_properties[0]);
  std::string names;
  for (TermId p : k.quantity_properties) names += (names.empty() ? "" : " and ") + local(c.kb, p);
  return (k.combination == c.terms.largest_value ? "larger of " : "smaller of ") + names;
}

void check_compare(const Context& c, const Constraint& k, TermId who, TermId whose_limit,
                   Action& a) {
  TermId lacking = kNoTerm;
  const auto value = quantity(c, k, who, lacking);
  auto limit = c.kb.number(whose_limit, k.limit_property);
  if (limit && !std::isfinite(*limit)) limit.reset();
  if (!value) return not_decidable(c, k, who, who, lacking, a, value, limit);
  if (!limit) return not_decidable(c, k, who, whose_limit, k.limit_property, a, value, limit);
  if (compare(c.terms, k.comparator, *value, *limit)) return;
  a.violations.push_back(
      Violation{k.name, k.kind, local(c.kb, who), value, limit,
                fmt::format("{} {} {} must be {} {} {} {} ({})", local(c.kb, who),
                            quantity_text(c, k), number_text(*value),
                            comparator_text(c.terms, k.comparator), local(c.kb, whose_limit),
                            local(c.kb, k.limit_property), number_text(*limit), k.name),
                ""});
}

bool is_member(const knowledge::KnowledgeBase& kb, TermId value, std::span<const TermId> set) {
  return std::any_of(set.begin(), set.end(),
                     [&](TermId s) { return s == value || kb.is_instance_of(value, s); });
}

void check_membership(const Context& c, const Constraint& k, const Participants& who, Action& a) {
  const TermId member = who.of(c.terms, k.member_role);
  const TermId set_owner = k.set_role != kNoTerm ? who.of(c.terms, k.set_role) : kNoTerm;
  if (member == kNoTerm || (k.set_role != kNoTerm && set_owner == kNoTerm)) return;
  const auto values = c.kb.objects(member, k.member_property);
  if (values.empty()) {
    if (!k.absent_satisfied) not_decidable(c, k, member, member, k.member_property, a);
    return;
  }
  std::vector<TermId> set = k.allowed;
  if (set_owner != kNoTerm) {
    if (k.set_property == kNoTerm) {
      set.push_back(set_owner);  // the participant itself (e.g. "holds the object")
    } else {
      const auto owned = c.kb.objects(set_owner, k.set_property);
      if (owned.empty() && k.allowed.empty())
        return not_decidable(c, k, member, set_owner, k.set_property, a);
      set.insert(set.end(), owned.begin(), owned.end());
    }
  }
  for (TermId v : sorted_by_name(c.kb, values)) {
    if (is_member(c.kb, v, set)) continue;
    std::string allowed;
    for (TermId s : sorted_by_name(c.kb, set))
      allowed += (allowed.empty() ? "" : ", ") + local(c.kb, s);
    a.violations.push_back(
        Violation{k.name, k.kind, local(c.kb, member), std::nullopt, std::nullopt,
                  fmt::format("{} {} {}, which is not among {} ({})", local(c.kb, member),
                              local(c.kb, k.member_property), local(c.kb, v),
                              allowed.empty() ? "(nothing)" : allowed, k.name),
                  ""});
  }
}

void check_free_slot(const Context& c, const Constraint& k, TermId who, TermId place, Action& a) {
  const auto& kb = c.kb;
  std::vector<TermId> slots;
  if (kb.is_instance_of(place, c.terms.slot_class))
    slots.push_back(place);
  else
    slots = sorted_by_name(kb, kb.objects(place, k.slot_property));
  if (slots.empty()) return not_decidable(c, k, who, place, k.slot_property, a);
  std::vector<double> size;
  for (TermId d : k.fit_dimensions) {
    const auto v = kb.number(who, d);
    if (!v) return not_decidable(c, k, who, who, d, a);
    size.push_back(*v);
  }
  std::string why;  // per slot, why it does not take the object
  TermId undecided = kNoTerm, undecided_property = kNoTerm;
  for (TermId slot : slots) {
    const auto occupants = kb.objects(slot, k.occupancy_property);
    // The object's own slot counts as free: picking it frees it, and a held object is in none.
    const auto other =
        std::find_if(occupants.begin(), occupants.end(), [&](TermId o) { return o != who; });
    if (other != occupants.end()) {
      why +=
          fmt::format("{}{} holds {}", why.empty() ? "" : "; ", local(kb, slot), local(kb, *other));
      continue;
    }
    bool fits = true, known = true;
    for (std::size_t i = 0; i < k.fit_dimensions.size() && fits; ++i) {
      const auto limit = kb.number(slot, k.fit_dimensions[i]);
      if (!limit) {
        known = false;
        undecided = slot;
        undecided_property = k.fit_dimensions[i];
        break;
      }
      if (!compare(c.terms, k.comparator, size[i], *limit)) {
        fits = false;
        why +=
            fmt::format("{}{} {} {} < {}", why.empty() ? "" : "; ", local(kb, slot),
                        local(kb, k.fit_dimensions[i]), number_text(*limit), number_text(size[i]));
      }
    }
    if (fits && known) return;  // a free slot that fits
  }
  if (undecided != kNoTerm) return not_decidable(c, k, who, undecided, undecided_property, a);
  a.violations.push_back(Violation{k.name, k.kind, local(kb, who), std::nullopt, std::nullopt,
                                   fmt::format("no free slot of {} fits {} ({}) ({})",
                                               local(kb, place), local(kb, who), why, k.name),
                                   ""});
}

}  // namespace

void check_constraint(const Context& c, const Constraint& k, const Participants& who, Action& a) {
  switch (k.form) {
    case ConstraintForm::Membership:
      return check_membership(c, k, who, a);
    case ConstraintForm::FreeSlot: {
      const TermId object = who.of(c.terms, k.quantity_role);
      const TermId place = who.of(c.terms, k.limit_role);
      if (object == kNoTerm || place == kNoTerm) return;
      return check_free_slot(c, k, object, place, a);
    }
    case ConstraintForm::Compare: {
      const TermId object = who.of(c.terms, k.quantity_role);
      const TermId limit = who.of(c.terms, k.limit_role);
      if (object == kNoTerm || limit == kNoTerm) return;
      return check_compare(c, k, object, limit, a);
    }
  }
}

}  // namespace airet::reasoner::detail
