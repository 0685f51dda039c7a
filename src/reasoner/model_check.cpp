// Airet's rules about a store (include/airet/reasoner/model_check.hpp): quantities, priors and
// action types, each reported at the line that states the fact at fault.
#include "airet/reasoner/model_check.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <tuple>
#include <unordered_set>

#include "airet/knowledge/vocabulary.hpp"
#include "util.hpp"

namespace airet::reasoner {

namespace {

namespace kn = airet::knowledge;
using kn::Diagnostic;
using kn::kNoTerm;
using kn::Severity;
using kn::TermId;
using kn::TermKind;
using kn::Triple;

struct ModelChecker {
  const kn::KnowledgeBase& kb;
  std::vector<Triple> asserted;
  std::vector<Diagnostic> out;

  TermId airet(std::string_view local) const {
    return kb.find_iri(std::string(kn::vocab::airet) + std::string(local));
  }
  TermId rdf_type() const { return kb.find_iri(std::string(kn::vocab::rdf) + "type"); }

  void report(std::optional<kn::SourceLocation> where, std::string check, std::string message,
              Severity severity = Severity::Error) {
    Diagnostic d{severity, {}, 0, std::move(check), std::move(message)};
    if (where) {
      d.file = where->file;
      d.line = where->line;
    }
    out.push_back(std::move(d));
  }
  void report(const Triple& t, std::string check, std::string message,
              Severity severity = Severity::Error) {
    report(kb.location(t), std::move(check), std::move(message), severity);
  }

  // Where a subject is first described (for a fact that is missing).
  std::optional<kn::SourceLocation> first_location(TermId subject) const {
    std::optional<kn::SourceLocation> best;
    for (const auto& fact : kb.facts_about(subject)) {
      if (fact.origin != kn::Origin::Asserted) continue;
      const auto loc = kb.location(fact.triple);
      if (loc && (!best || std::tie(loc->file, loc->line) < std::tie(best->file, best->line)))
        best = loc;
    }
    return best;
  }

  // Where `subject` is stated to be a `cls` (directly), else where it is first described.
  std::optional<kn::SourceLocation> typed_at(TermId subject, TermId cls) const {
    if (auto loc = kb.location({subject, rdf_type(), cls})) return loc;
    return first_location(subject);
  }

  // Named individuals of `cls` (entailed), by name; classes typed by punning left out.
  std::vector<TermId> individuals_of(TermId cls) const {
    if (cls == kNoTerm) return {};
    const TermId owl_class = kb.find_iri(std::string(kn::vocab::owl) + "Class");
    std::vector<TermId> found;
    for (TermId i : kb.instances_of(cls))
      if (kb.term(i).kind == TermKind::Iri && !(owl_class && kb.is_instance_of(i, owl_class)))
        found.push_back(i);
    return detail::sorted_by_name(kb, found);
  }

  // ---- quantities ----------------------------------------------------------------------------
  void quantities() {
    std::unordered_set<TermId> quantity;
    for (const char* n : {"width", "height", "depth", "mass", "gripMaxWidth", "gripMinWidth",
                          "gripPayload", "armPayload"})
      if (TermId p = airet(n)) quantity.insert(p);
    for (const auto& t : asserted) {
      if (!quantity.count(t.predicate)) continue;
      const kn::Term& o = kb.term(t.object);
      const std::string what = kb.display(t.predicate) + " of " + kb.display(t.subject);
      if (o.kind != TermKind::Literal || (!o.has_number && !is_numeric(o)))
        report(t, "datatype", what + " must be a number (xsd:double), not " + kb.display(t.object));
      else if (o.has_number && !std::isfinite(o.number))
        report(t, "dimension", what + " is " + o.text + ": a quantity must be a finite number");
      else if (o.has_number && o.number < 0)
        report(t, "dimension", what + " is negative (" + o.text + ")");
    }
    // Required quantities, by the class that needs them.
    auto require = [&](TermId cls, std::vector<std::string_view> any_of, const char* what) {
      for (TermId ind : individuals_of(cls)) {
        std::string wanted;
        bool present = false;
        for (auto name : any_of) {
          wanted += (wanted.empty() ? "" : " or ") + std::string("airet:") + std::string(name);
          const TermId p = airet(name);
          if (p && !kb.objects(ind, p).empty()) present = true;
        }
        if (!present)
          report(first_location(ind), "dimension",
                 kb.display(ind) + " (" + what + ") has no " + wanted);
      }
    };
    const TermId product = airet("Product");
    require(product, {"width"}, "a product");
    require(product, {"height"}, "a product");
    require(product, {"depth"}, "a product");
    require(airet("ServoElectricGripper"), {"gripMaxWidth"}, "a servo-electric gripper");
    require(airet("VacuumGripper"), {"gripMinWidth"}, "a vacuum gripper");
    require(airet("Gripper"), {"gripMaxWidth", "gripMinWidth"}, "a gripper");
  }

  // A literal of a numeric XSD datatype whose lexical form was refused at load (reported there).
  bool is_numeric(const kn::Term& literal) const {
    const std::string& dt = kb.term(literal.datatype).text;
    if (dt.rfind(kn::vocab::xsd, 0) != 0) return false;
    static const std::set<std::string> numeric = {"double",
                                                  "float",
                                                  "decimal",
                                                  "integer",
                                                  "int",
                                                  "long",
                                                  "short",
                                                  "byte",
                                                  "nonNegativeInteger",
                                                  "positiveInteger",
                                                  "nonPositiveInteger",
                                                  "negativeInteger",
                                                  "unsignedLong",
                                                  "unsignedInt",
                                                  "unsignedShort",
                                                  "unsignedByte"};
    return numeric.count(dt.substr(kn::vocab::xsd.size())) > 0;
  }

  // ---- priors ---------------------------------------------------------------------------------
  void prior_values() {
    const TermId value = airet("valuePriorPlan"), failed = airet("failedPriorPlan");
    for (const auto& t : asserted) {
      if (t.predicate == kNoTerm || (t.predicate != value && t.predicate != failed)) continue;
      const kn::Term& o = kb.term(t.object);
      if (!o.has_number) continue;  // a datatype error, reported by the knowledge room
      const std::string what =
          kb.display(t.predicate) + " of " + kb.display(t.subject) + " is " + o.text;
      if (!std::isfinite(o.number))
        report(t, "prior-range", what + ": a prior must be a finite number in [0, 1]");
      else if (!(o.number >= 0.0 && o.number <= 1.0))
        report(t, "prior-range", what + ", outside [0, 1]");
    }
  }

  void prior_cycles() {
    const TermId has_prior = airet("hasPriorOverPlans");
    if (has_prior == kNoTerm) return;
    std::map<TermId, std::vector<TermId>> edges;
    for (const auto& t : asserted)
      if (t.predicate == has_prior) edges[t.subject].push_back(t.object);
    for (auto& [s, v] : edges) std::sort(v.begin(), v.end());
    std::map<TermId, int> state;  // 0 new, 1 on the path, 2 done
    std::vector<TermId> path;
    std::set<std::vector<TermId>> reported;
    std::function<void(TermId)> visit = [&](TermId at) {
      state[at] = 1;
      path.push_back(at);
      for (TermId next : edges[at]) {
        if (state[next] == 1) {
          std::vector<TermId> cycle(std::find(path.begin(), path.end(), next), path.end());
          auto canon = cycle;
          std::rotate(canon.begin(), std::min_element(canon.begin(), canon.end()), canon.end());
          if (!reported.insert(canon).second) continue;
          std::string text;
          for (TermId c : cycle) text += kb.display(c) + " -> ";
          text += kb.display(next);
          report(Triple{at, has_prior, next}, "prior-cycle",
                 "cycle in airet:hasPriorOverPlans: " + text + " (the priors must form a DAG)");
        } else if (state[next] == 0) {
          visit(next);
        }
      }
      path.pop_back();
      state[at] = 2;
    };
    for (const auto& [s, v] : edges)
      if (state[s] == 0) visit(s);
  }

  // A node linked with airet:hasPriorOverPlans that no file describes: the reasoner could only
  // make its value up, so the action it belongs to would be undecidable.
  void undescribed_prior_nodes() {
    const TermId has_prior = airet("hasPriorOverPlans");
    if (has_prior == kNoTerm) return;
    std::set<TermId> seen;
    for (const auto& t : asserted) {
      if (t.predicate != has_prior || !seen.insert(t.object).second) continue;
      const auto facts = kb.facts_about(t.object);
      const bool described = std::any_of(facts.begin(), facts.end(), [](const kn::Fact& f) {
        return f.origin == kn::Origin::Asserted;
      });
      if (!described)
        report(t, "prior-node",
               kb.display(t.object) + " (a prior node of " + kb.display(t.subject) +
                   ") is described nowhere: give it an airet:valuePriorPlan or sub-factors "
                   "(a misspelt name?)");
    }
  }

  // ---- action individuals ------------------------------------------------------------------
  struct TypeRule {
    TermId type, root;
    std::vector<TermId> grippers, shapes;
  };

  std::vector<TypeRule> type_rules(const std::vector<TermId>& roots) const {
    std::vector<TypeRule> rules;
    const TermId for_gripper = airet("forGripperType"), for_shape = airet("forProductShape");
    for (TermId root : roots) {
      std::vector<TermId> classes(kb.subclasses(root).begin(), kb.subclasses(root).end());
      classes.push_back(root);
      for (TermId cls : detail::sorted_by_name(kb, classes)) {
        TypeRule r{cls, root, {}, {}};
        if (for_gripper) r.grippers = kb.annotation_values(cls, for_gripper);
        if (for_shape) r.shapes = kb.annotation_values(cls, for_shape);
        if (!r.grippers.empty() || !r.shapes.empty()) rules.push_back(std::move(r));
      }
    }
    return rules;
  }

  std::string names(const std::vector<TermId>& ids) const {
    std::string s;
    for (TermId id : ids) s += (s.empty() ? "" : " or ") + kb.display(id);
    return s;
  }

  void action_types() {
    const TermId pick = airet("PickAction"), place = airet("PlaceAction"),
                 move = airet("MoveAction");
    std::vector<TermId> roots;
    for (TermId r : {pick, place, move})
      if (r != kNoTerm) roots.push_back(r);
    const auto rules = type_rules(roots);
    const TermId product = airet("Product");
    for (const auto& rule : rules)
      for (TermId shape : rule.shapes)
        if (product != kNoTerm && !kb.is_subclass_of(shape, product))
          report(first_location(rule.type), "action-type",
                 kb.display(rule.type) + " is for the product shape " + kb.display(shape) +
                     ", which is not a sub-class of airet:Product");

    const TermId uses_gripper = airet("usesGripper"), uses_arm = airet("usesArm"),
                 action_of = airet("actionOf"), has_gripper = airet("hasGripper"),
                 has_arm = airet("hasArm");
    for (TermId root : roots)
      for (TermId action : individuals_of(root)) {
        // The annotated types it has, most specific first (a type and its super-class agree).
        std::vector<const TypeRule*> mine;
        for (const auto& rule : rules)
          if (kb.is_instance_of(action, rule.type)) mine.push_back(&rule);
        std::vector<const TypeRule*> specific;
        for (const TypeRule* r : mine)
          if (std::none_of(mine.begin(), mine.end(), [&](const TypeRule* o) {
                return o != r && kb.is_subclass_of(o->type, r->type);
              }))
            specific.push_back(r);
        if (specific.size() > 1) {
          std::string types;
          for (const TypeRule* r : specific)
            types += (types.empty() ? "" : " and ") + kb.display(r->type);
          report(typed_at(action, specific[1]->type), "action-type",
                 kb.display(action) + " is both " + types +
                     ", action types for different grippers or product shapes: give it one");
        }
        const TermId gripper = uses_gripper ? kb.object(action, uses_gripper) : kNoTerm;
        for (const TypeRule* r : specific) {
          if (gripper == kNoTerm || r->grippers.empty()) continue;
          const bool fits = std::any_of(r->grippers.begin(), r->grippers.end(),
                                        [&](TermId g) { return kb.is_instance_of(gripper, g); });
          if (fits) continue;
          // The type of the same task and shape that this gripper does fit, if any.
          std::string hint;
          for (const auto& other : rules)
            if (other.root == r->root && other.shapes == r->shapes &&
                std::any_of(other.grippers.begin(), other.grippers.end(),
                            [&](TermId g) { return kb.is_instance_of(gripper, g); })) {
              hint = ": type it " + kb.display(other.type);
              break;
            }
          std::string gripper_types;
          for (TermId t : kb.most_specific_types(gripper))
            gripper_types += (gripper_types.empty() ? "" : ", ") + kb.display(t);
          report(typed_at(action, r->type), "action-type",
                 kb.display(action) + " is a " + kb.display(r->type) + ", an action for a " +
                     names(r->grippers) + ", but it uses " + kb.display(gripper) + " (" +
                     gripper_types + ")" + hint);
        }
        // Its parts belong together: the gripper on the arm, the arm on the robot.
        const TermId arm = uses_arm ? kb.object(action, uses_arm) : kNoTerm;
        const TermId robot = action_of ? kb.object(action, action_of) : kNoTerm;
        if (arm != kNoTerm && gripper != kNoTerm && has_gripper &&
            !detail::contains(kb.objects(arm, has_gripper), gripper))
          report(Triple{action, uses_gripper, gripper}, "action-type",
                 kb.display(action) + " uses " + kb.display(gripper) +
                     ", which is not a gripper "
                     "of its arm " +
                     kb.display(arm) + " (airet:hasGripper)");
        if (arm != kNoTerm && robot != kNoTerm && has_arm &&
            !detail::contains(kb.objects(robot, has_arm), arm))
          report(Triple{action, uses_arm, arm}, "action-type",
                 kb.display(action) + " uses " + kb.display(arm) + ", which is not an arm of " +
                     kb.display(robot) + " (airet:hasArm)");
        prior_side(action, robot, arm, gripper);
      }
  }

  // An action's prior nodes (its roots) that are about another arm or gripper of the same robot:
  // the classic copy of a left-arm action to the right arm with one name left unchanged.
  void prior_side(TermId action, TermId robot, TermId arm, TermId gripper) {
    const TermId has_prior = airet("hasPriorOverPlans"), prior_of = airet("priorOf"),
                 has_arm = airet("hasArm"), has_gripper = airet("hasGripper");
    if (robot == kNoTerm || arm == kNoTerm || !has_prior || !prior_of || !has_arm) return;
    std::set<TermId> other_parts;
    for (TermId a : kb.objects(robot, has_arm)) {
      if (a == arm) continue;
      other_parts.insert(a);
      if (has_gripper)
        for (TermId g : kb.objects(a, has_gripper))
          if (g != gripper) other_parts.insert(g);
    }
    for (TermId node : detail::sorted_by_name(kb, kb.objects(action, has_prior))) {
      const TermId of = kb.object(node, prior_of);
      if (of != kNoTerm && other_parts.count(of))
        report(Triple{action, has_prior, node}, "prior-side",
               kb.display(action) + " uses " + kb.display(arm) + " but its prior node " +
                   kb.display(node) + " is about " + kb.display(of) + " (airet:priorOf)");
    }
  }
};

}  // namespace

std::vector<kn::Diagnostic> check_model(const kn::KnowledgeBase& kb) {
  ModelChecker c{kb, {}, {}};
  kb.for_each_fact([&](const kn::Fact& f) {
    if (f.origin == kn::Origin::Asserted) c.asserted.push_back(f.triple);
  });
  // for_each_fact's order is unspecified: sort so that the first of several reports is stable.
  std::sort(c.asserted.begin(), c.asserted.end(), [](const Triple& a, const Triple& b) {
    return std::tie(a.subject, a.predicate, a.object) < std::tie(b.subject, b.predicate, b.object);
  });
  c.quantities();
  c.prior_values();
  c.prior_cycles();
  c.undescribed_prior_nodes();
  c.action_types();
  std::stable_sort(c.out.begin(), c.out.end(), [](const Diagnostic& a, const Diagnostic& b) {
    return std::tie(a.file, a.line) < std::tie(b.file, b.line);
  });
  return c.out;
}

std::vector<kn::Diagnostic> check_store(const kn::KnowledgeBase& kb) {
  auto diagnostics = kb.validate();
  auto model = check_model(kb);
  diagnostics.insert(diagnostics.end(), model.begin(), model.end());
  std::stable_sort(diagnostics.begin(), diagnostics.end(),
                   [](const kn::Diagnostic& a, const kn::Diagnostic& b) {
                     return std::tie(a.file, a.line) < std::tie(b.file, b.line);
                   });
  return diagnostics;
}

}  // namespace airet::reasoner
