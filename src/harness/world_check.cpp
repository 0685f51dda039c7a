// The robot's knowledge against the simulator's truth (include/airet/harness/world_check.hpp).
#include "airet/harness/world_check.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <optional>
#include <tuple>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "airet/knowledge/vocabulary.hpp"

namespace airet::harness {

namespace {

namespace kn = airet::knowledge;
using kn::kNoTerm;
using kn::TermId;

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

std::string number_text(double v) {
  return fmt::format("{:g}", v);
}

struct Comparer {
  const sim::World& world;
  const kn::KnowledgeBase& kb;
  std::vector<Disagreement> out;

  TermId airet(std::string_view local) const {
    return kb.find_iri(std::string(kn::vocab::airet) + std::string(local));
  }

  // Where the knowledge says (subject, property, value), else where it first describes subject.
  void locate(Disagreement& d, TermId subject, TermId property, TermId value) const {
    std::optional<kn::SourceLocation> at;
    if (property != kNoTerm && value != kNoTerm) at = kb.location({subject, property, value});
    if (!at && subject != kNoTerm)
      for (const auto& f : kb.facts_about(subject))
        if (auto loc = kb.location(f.triple);
            loc && (!at || std::tie(loc->file, loc->line) < std::tie(at->file, at->line)))
          at = loc;
    if (at) {
      d.file = at->file;
      d.line = static_cast<int>(at->line);
    }
  }

  void disagree(const std::string& subject, const std::string& property, std::string world_value,
                std::string known, TermId s = kNoTerm, TermId p = kNoTerm, TermId o = kNoTerm) {
    Disagreement d{subject, property, std::move(world_value), std::move(known), {}, 0};
    locate(d, s, p, o);
    out.push_back(std::move(d));
  }

  // The individual the world names, or a disagreement saying the knowledge does not know it.
  TermId known(const std::string& name, const char* what) {
    const TermId id = kb.resolve(name);
    if (id == kNoTerm) disagree(name, "name", what, "");
    return id;
  }

  void same_number(const std::string& name, TermId s, const char* property, double truth) {
    const TermId p = airet(property);
    if (p == kNoTerm) return;
    const TermId value = kb.object(s, p);
    const std::string prop = std::string("airet:") + property;
    if (value == kNoTerm) {
      disagree(name, prop, number_text(truth), "", s);
      return;
    }
    const kn::Term& t = kb.term(value);
    if (!t.has_number) {
      disagree(name, prop, number_text(truth), t.text, s, p, value);
      return;
    }
    if (std::abs(t.number - truth) > 1e-9 * std::max(1.0, std::abs(truth)))
      disagree(name, prop, number_text(truth), number_text(t.number), s, p, value);
  }

  void products() {
    const TermId box = airet("BoxProduct"), cylinder = airet("CylinderProduct"),
                 bottle = airet("BottleProduct"), material = airet("hasMaterial");
    for (const sim::Product& p : world.products) {
      const TermId id = known(p.name, "a product");
      if (id == kNoTerm) continue;
      const bool shape_ok = p.shape == sim::Shape::box
                                ? box != kNoTerm && kb.is_instance_of(id, box)
                                : (cylinder != kNoTerm && kb.is_instance_of(id, cylinder)) ||
                                      (bottle != kNoTerm && kb.is_instance_of(id, bottle));
      if (!shape_ok) {
        std::string types;
        for (TermId t : kb.most_specific_types(id))
          types += (types.empty() ? "" : ", ") + kb.display(t);
        disagree(p.name, "shape", std::string(sim::to_string(p.shape)), types, id);
      }
      same_number(p.name, id, "width", p.width);
      same_number(p.name, id, "height", p.height);
      same_number(p.name, id, "depth", p.depth);
      same_number(p.name, id, "mass", p.mass);
      if (material != kNoTerm && !p.material.empty()) {
        const TermId m = kb.object(id, material);
        const std::string knows = m == kNoTerm ? "" : lower(std::string(kb.local_name(m)));
        if (knows != p.material)
          disagree(p.name, "airet:hasMaterial", p.material, knows, id, material, m);
      }
    }
    // Products the robot believes in that the world does not hold.
    if (const TermId product = airet("Product"); product != kNoTerm)
      for (TermId id : kb.instances_of(product)) {
        if (kb.term(id).kind != kn::TermKind::Iri) continue;
        const std::string name(kb.local_name(id));
        if (world.product_index(name) == sim::no_index) disagree(name, "name", "", "a product", id);
      }
  }

  void robots() {
    const TermId has_arm = airet("hasArm"), has_gripper = airet("hasGripper"), side = airet("side"),
                 servo = airet("ServoElectricGripper"), vacuum = airet("VacuumGripper"),
                 seals = airet("sealsMaterial");
    for (const sim::Robot& r : world.robots) {
      const TermId robot = known(r.name, "a robot");
      if (robot == kNoTerm) continue;
      for (const sim::Arm& a : r.arms) {
        const TermId arm = known(a.name, "an arm");
        if (arm == kNoTerm) continue;
        if (has_arm != kNoTerm) {
          const auto arms = kb.objects(robot, has_arm);
          if (std::find(arms.begin(), arms.end(), arm) == arms.end())
            disagree(r.name, "airet:hasArm", a.name, "", robot);
        }
        if (side != kNoTerm) {
          const auto s = kb.text(arm, side);
          if (s.value_or("") != a.side)
            disagree(a.name, "airet:side", a.side, s.value_or(""), arm, side, kb.object(arm, side));
        }
        if (a.payload > 0) same_number(a.name, arm, "armPayload", a.payload);
        const sim::Gripper& g = a.gripper;
        const TermId gripper = known(g.name, "a gripper");
        if (gripper == kNoTerm) continue;
        if (has_gripper != kNoTerm) {
          const auto grippers = kb.objects(arm, has_gripper);
          if (std::find(grippers.begin(), grippers.end(), gripper) == grippers.end()) {
            std::string knows;
            for (TermId x : grippers)
              knows += (knows.empty() ? "" : ", ") + std::string(kb.local_name(x));
            disagree(a.name, "airet:hasGripper", g.name, knows, arm, has_gripper,
                     grippers.empty() ? kNoTerm : grippers.front());
          }
        }
        const bool is_vacuum = g.type == sim::GripperType::vacuum;
        const TermId cls = is_vacuum ? vacuum : servo;
        if (cls != kNoTerm && !kb.is_instance_of(gripper, cls)) {
          std::string types;
          for (TermId t : kb.most_specific_types(gripper))
            types += (types.empty() ? "" : ", ") + kb.display(t);
          disagree(g.name, "gripper type", std::string(sim::to_string(g.type)), types, gripper);
        }
        if (is_vacuum) {
          same_number(g.name, gripper, "gripMinWidth", g.min_contact_width);
          if (seals != kNoTerm) {
            std::vector<std::string> knows;
            for (TermId m : kb.objects(gripper, seals))
              knows.push_back(lower(std::string(kb.local_name(m))));
            auto truth = g.holds_surfaces;
            std::sort(knows.begin(), knows.end());
            std::sort(truth.begin(), truth.end());
            if (knows != truth)
              disagree(g.name, "airet:sealsMaterial", fmt::format("{}", fmt::join(truth, ", ")),
                       fmt::format("{}", fmt::join(knows, ", ")), gripper);
          }
        } else {
          same_number(g.name, gripper, "gripMaxWidth", g.max_opening);
        }
        if (g.payload > 0) same_number(g.name, gripper, "gripPayload", g.payload);
      }
    }
    for (const sim::Component& c : world.components) (void)known(c.name, "a component");
  }

  void places() {
    const TermId has_slot = airet("hasSlot"), occupied_by = airet("occupiedBy");
    for (const sim::Place& place : world.places) {
      const TermId id = known(place.name, "a place");
      if (id == kNoTerm) continue;
      for (sim::Index i : place.slots) {
        const sim::Slot& s = world.slots[i];
        const TermId slot = known(s.name, "a slot");
        if (slot == kNoTerm) continue;
        if (has_slot != kNoTerm) {
          const auto slots = kb.objects(id, has_slot);
          if (std::find(slots.begin(), slots.end(), slot) == slots.end())
            disagree(place.name, "airet:hasSlot", s.name, "", id);
        }
        same_number(s.name, slot, "width", s.width);
        same_number(s.name, slot, "height", s.height);
        same_number(s.name, slot, "depth", s.depth);
        if (occupied_by == kNoTerm) continue;
        std::string occupant;
        for (const sim::Product& p : world.products)
          if (p.slot == i) occupant = p.name;
        const TermId o = kb.object(slot, occupied_by);
        const std::string knows = o == kNoTerm ? "" : std::string(kb.local_name(o));
        if (knows != occupant)
          disagree(s.name, "airet:occupiedBy", occupant, knows, slot, occupied_by, o);
      }
    }
  }
};

}  // namespace

std::string Disagreement::to_string() const {
  std::string where =
      file.empty() ? "" : (line > 0 ? fmt::format("{}:{}: ", file, line) : file + ": ");
  auto shown = [](const std::string& v) { return v.empty() ? std::string("(none)") : v; };
  return fmt::format("{}{} {}: knowledge {}, world {}", where, subject, property, shown(knowledge),
                     shown(world));
}

std::vector<Disagreement> compare_with_knowledge(const sim::World& world,
                                                 const kn::KnowledgeBase& kb) {
  Comparer c{world, kb, {}};
  c.products();
  c.robots();
  c.places();
  return c.out;
}

}  // namespace airet::harness
