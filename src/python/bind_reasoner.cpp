// airet.Reasoner: the reasoner's answer as typed objects with the fields of `airet reason --json`
// (empty names are None there and here), fault reports and outcome learning.
#include <memory>
#include <optional>
#include <string>

#include <pybind11/stl.h>

#include "airet/reasoner/reasoner.hpp"
#include "bindings.hpp"
#include "handles.hpp"

namespace py = pybind11;
namespace rs = airet::reasoner;

namespace airet::python {
namespace {

// The reasoner refers to the knowledge base: it keeps the handle (and shares its mutex).
struct ReasonerHandle {
  KnowledgeHandlePtr kb;
  std::unique_ptr<rs::Reasoner> reasoner;
};

py::object name_or_none(const std::string& s) {
  return s.empty() ? py::object(py::none()) : py::object(py::str(s));
}

// T is the bound class: name it (none_if_empty<rs::Action>) for a field T inherits, else T is
// deduced as the base, which Python does not know, and the getter fails when it is called.
template <class T>
auto none_if_empty(std::string T::*field) {
  return [field](const T& self) { return name_or_none(self.*field); };
}

rs::Options make_options(bool learning, double infeasible_prior, double idle_prior,
                         double default_failed_prior, double learning_strength) {
  rs::Options o;
  o.learning = learning;
  o.infeasible_prior = infeasible_prior;
  o.idle_prior = idle_prior;
  o.default_failed_prior = default_failed_prior;
  o.learning_strength = learning_strength;
  return o;
}

}  // namespace

void bind_reasoner(py::module_& m) {
  py::class_<rs::Violation>(m, "Violation", "A hard constraint an action breaks (or cannot decide)")
      .def_readonly("constraint", &rs::Violation::constraint)
      .def_readonly("kind", &rs::Violation::kind)
      .def_readonly("subject", &rs::Violation::subject)
      .def_readonly("value", &rs::Violation::value)
      .def_readonly("limit", &rs::Violation::limit)
      .def_readonly("message", &rs::Violation::message)
      .def_property_readonly("missing", none_if_empty(&rs::Violation::missing))
      .def("__repr__",
           [](const rs::Violation& v) { return "<airet.Violation " + v.message + ">"; });

  py::class_<rs::Factor>(m, "Factor", "One node of the action's Bayesian network")
      .def_readonly("node", &rs::Factor::node)
      .def_readonly("value", &rs::Factor::value)
      .def_readonly("parent", &rs::Factor::parent)
      .def("__repr__", [](const rs::Factor& f) {
        return "<airet.Factor " + f.node + " " + std::to_string(f.value) + " <- " + f.parent + ">";
      });

  py::class_<rs::Action>(m, "Action", "A candidate action with its prior E")
      .def_readonly("id", &rs::Action::id)
      .def_property_readonly("action_type", none_if_empty<rs::Action>(&rs::Action::action_type))
      .def_property_readonly("arm", none_if_empty<rs::Action>(&rs::Action::arm))
      .def_property_readonly("side", none_if_empty<rs::Action>(&rs::Action::side))
      .def_property_readonly("gripper", none_if_empty<rs::Action>(&rs::Action::gripper))
      .def_property_readonly("gripper_type", none_if_empty<rs::Action>(&rs::Action::gripper_type))
      .def_readonly("feasible", &rs::Action::feasible)
      .def_readonly("decidable", &rs::Action::decidable)
      .def_readonly("prior", &rs::Action::prior)
      .def_readonly("reliability", &rs::Action::reliability)
      .def_readonly("violations", &rs::Action::violations)
      .def_readonly("factors", &rs::Action::factors)
      .def("__repr__", [](const rs::Action& a) {
        return "<airet.Action " + a.id + (a.feasible ? " feasible" : " infeasible") +
               " prior=" + std::to_string(a.prior) + ">";
      });

  py::class_<rs::Answer>(m, "Answer", "The reasoner's answer to one query")
      .def_property_readonly("query",
                             [](const rs::Answer& a) {
                               py::dict q;
                               q["robot"] = a.query.robot;
                               q["task"] = std::string(rs::to_string(a.query.task));
                               q["object"] = a.query.object;
                               q["target"] = a.query.target;
                               return q;
                             })
      .def_readonly("actions", &rs::Answer::actions)
      .def_readonly("idle_prior", &rs::Answer::idle_prior)
      .def_property_readonly("idle",
                             [](const rs::Answer& a) {
                               py::dict d;
                               d["prior"] = a.idle_prior;
                               return d;
                             })
      .def_readonly("elapsed_us", &rs::Answer::elapsed_us)
      .def(
          "to_json",
          [](const rs::Answer& a, bool with_timing) { return rs::to_json(a, with_timing).dump(); },
          py::arg("with_timing") = true, "The `airet reason --json` document, as a string.")
      .def("__repr__", [](const rs::Answer& a) {
        return "<airet.Answer " + a.query.robot + " " + std::string(rs::to_string(a.query.task)) +
               " " + a.query.object + ": " + std::to_string(a.actions.size()) + " actions>";
      });

  py::class_<ReasonerHandle>(m, "Reasoner",
                             "The Airet reasoner over a KnowledgeBase: candidate actions, hard "
                             "constraints and the prior over plans E")
      .def(py::init([](KnowledgeHandlePtr kb, bool learning, double infeasible_prior,
                       double idle_prior, double default_failed_prior, double learning_strength) {
             auto h = std::make_unique<ReasonerHandle>();
             h->kb = kb;
             const rs::Options o = make_options(learning, infeasible_prior, idle_prior,
                                                default_failed_prior, learning_strength);
             locked(kb->mutex, [&] { h->reasoner = std::make_unique<rs::Reasoner>(kb->kb, o); });
             return h;
           }),
           py::arg("kb"), py::kw_only(), py::arg("learning") = false,
           py::arg("infeasible_prior") = 1e-16, py::arg("idle_prior") = 1.0,
           py::arg("default_failed_prior") = 0.03, py::arg("learning_strength") = 20.0)
      .def(
          "reason",
          [](ReasonerHandle& h, const std::string& robot, const std::string& task,
             const std::string& object, std::optional<std::string> target,
             std::optional<std::map<std::string, bool>> evidence) {
            rs::Query q;
            q.robot = robot;
            const auto t = rs::parse_task(task);
            if (!t)
              throw py::value_error("task must be 'pick', 'place' or 'move', not '" + task + "'");
            q.task = *t;
            q.object = object;
            q.target = std::move(target);
            if (evidence)
              for (const auto& [component, works] : *evidence)
                q.evidence.push_back({component, works});
            return without_gil(h.kb->mutex, [&] { return h.reasoner->reason(q); });
          },
          py::arg("robot"), py::arg("task"), py::arg("object"), py::arg("target") = py::none(),
          py::arg("evidence") = py::none(),
          "evidence: {component: works} observed as hard evidence in the network.")
      .def(
          "report_fault",
          [](ReasonerHandle& h, const std::string& component) {
            without_gil(h.kb->mutex, [&] { h.reasoner->report_fault(component); });
          },
          py::arg("component"), "Asserts component airet:hasHealth airet:Failed (journalled).")
      .def(
          "report_repair",
          [](ReasonerHandle& h, const std::string& component) {
            without_gil(h.kb->mutex, [&] { h.reasoner->report_repair(component); });
          },
          py::arg("component"))
      .def(
          "record_outcome",
          [](ReasonerHandle& h, const std::string& action_id, bool success) {
            return without_gil(h.kb->mutex,
                               [&] { return h.reasoner->record_outcome(action_id, success); });
          },
          py::arg("action_id"), py::arg("success"),
          "Learns from an outcome (learning=True); returns False with learning off.")
      .def("invalidate",
           [](ReasonerHandle& h) { locked(h.kb->mutex, [&] { h.reasoner->invalidate(); }); })
      .def_property_readonly("evaluations", [](ReasonerHandle& h) {
        return locked(h.kb->mutex, [&] { return h.reasoner->evaluations(); });
      });
}

}  // namespace airet::python
