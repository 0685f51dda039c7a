// airet.bt: load and tick BehaviorTree.CPP v4 trees, read and write blackboards, and register
// nodes implemented in Python (a function for a synchronous action or a condition, a class with
// on_start / on_running / on_halted for an asynchronous action). Ticking releases the GIL; a
// Python node takes it back while it runs.
#include <chrono>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "airet/bt/factory.hpp"
#include "airet/bt/node.hpp"
#include "bindings.hpp"

namespace py = pybind11;

namespace airet::python {
namespace {

using bt::Any;
using bt::NodeStatus;
using bt::TreeNode;

// A Python object owned by C++ code that may drop it without the GIL.
using PyRef = std::shared_ptr<py::object>;
PyRef hold(py::object o) {
  return PyRef(new py::object(std::move(o)), [](py::object* p) {
    py::gil_scoped_acquire gil;
    delete p;
  });
}

NodeStatus to_status(const py::handle& r, const std::string& node) {
  if (py::isinstance<NodeStatus>(r)) return r.cast<NodeStatus>();
  if (py::isinstance<py::bool_>(r))
    return r.cast<bool>() ? NodeStatus::SUCCESS : NodeStatus::FAILURE;
  if (py::isinstance<py::str>(r)) return bt::convertFromString<NodeStatus>(r.cast<std::string>());
  throw bt::RuntimeError("Python node [" + node +
                         "] must return an airet.bt.NodeStatus, a bool or a status name");
}

py::object to_python(const Any& v) {
  if (v.empty()) return py::none();
  if (v.isString()) return py::str(v.cast<std::string>());
  if (v.type() == typeid(bool)) return py::bool_(v.cast<bool>());
  if (v.isIntegral()) return py::int_(v.cast<std::int64_t>());
  if (v.isNumber()) return py::float_(v.cast<double>());
  return py::str(v.cast<std::string>());
}

template <class Setter>
void from_python(const py::handle& value, Setter&& set) {
  if (py::isinstance<py::bool_>(value))
    set(value.cast<bool>());
  else if (py::isinstance<py::int_>(value))
    set(value.cast<std::int64_t>());
  else if (py::isinstance<py::float_>(value))
    set(value.cast<double>());
  else if (py::isinstance<py::str>(value))
    set(value.cast<std::string>());
  else
    throw py::type_error("blackboard values from Python are bool, int, float or str");
}

py::object get_input(const TreeNode& node, const std::string& key, const py::object& type) {
  auto fail = [&](const std::string& error) -> py::object { throw py::key_error(error); };
  if (type.is_none()) {
    auto r = node.getInput<Any>(key);
    return r ? to_python(r.value()) : fail(r.error());
  }
  if (type.ptr() == reinterpret_cast<PyObject*>(&PyBool_Type)) {
    auto r = node.getInput<bool>(key);
    return r ? py::object(py::bool_(r.value())) : fail(r.error());
  }
  if (type.ptr() == reinterpret_cast<PyObject*>(&PyLong_Type)) {
    auto r = node.getInput<std::int64_t>(key);
    return r ? py::object(py::int_(r.value())) : fail(r.error());
  }
  if (type.ptr() == reinterpret_cast<PyObject*>(&PyFloat_Type)) {
    auto r = node.getInput<double>(key);
    return r ? py::object(py::float_(r.value())) : fail(r.error());
  }
  if (type.ptr() == reinterpret_cast<PyObject*>(&PyUnicode_Type)) {
    auto r = node.getInput<std::string>(key);
    return r ? py::object(py::str(r.value())) : fail(r.error());
  }
  throw py::type_error("get_input type must be None, bool, int, float or str");
}

bt::PortsList make_ports(const py::object& inputs, const std::vector<std::string>& outputs) {
  bt::PortsList ports;
  if (py::isinstance<py::dict>(inputs)) {
    for (auto [k, v] : inputs.cast<py::dict>()) {
      auto port = bt::InputPort(k.cast<std::string>());
      if (!v.is_none()) port.second.setDefault(py::str(v).cast<std::string>());
      ports.insert(std::move(port));
    }
  } else if (!inputs.is_none()) {
    for (py::handle k : inputs) ports.insert(bt::InputPort(k.cast<std::string>()));
  }
  for (const auto& k : outputs) {  // a name that is an input too is an in/out port
    if (ports.count(k))
      ports.insert_or_assign(k, bt::BidirectionalPort(k).second);
    else
      ports.insert(bt::OutputPort(k));
  }
  return ports;
}

// An asynchronous action whose behaviour is a Python object (one per node instance).
class PythonStatefulNode : public bt::StatefulActionNode {
 public:
  PythonStatefulNode(const std::string& name, const bt::NodeConfig& config, const PyRef& cls)
      : StatefulActionNode(name, config) {
    py::gil_scoped_acquire gil;
    impl_ = hold((*cls)());
  }
  NodeStatus onStart() override { return call("on_start"); }
  NodeStatus onRunning() override { return call("on_running"); }
  void onHalted() override {
    py::gil_scoped_acquire gil;
    if (py::hasattr(*impl_, "on_halted")) impl_->attr("on_halted")(self());
  }

 private:
  py::object self() {
    return py::cast(static_cast<TreeNode*>(this), py::return_value_policy::reference);
  }
  NodeStatus call(const char* method) {
    py::gil_scoped_acquire gil;
    return to_status(impl_->attr(method)(self()), fullPath());
  }
  PyRef impl_;
};

bt::TickFunctor python_tick(py::function fn) {
  PyRef f = hold(std::move(fn));
  return [f](TreeNode& node) {
    py::gil_scoped_acquire gil;
    return to_status((*f)(py::cast(&node, py::return_value_policy::reference)), node.fullPath());
  };
}

template <class F>
NodeStatus ticking(F&& fn) {
  py::gil_scoped_release release;
  return std::forward<F>(fn)();
}

}  // namespace

void bind_bt(py::module_& m) {
  auto bt_module = m.def_submodule("bt", "Behaviour trees in BehaviorTree.CPP v4 XML");

  py::enum_<NodeStatus>(bt_module, "NodeStatus")
      .value("IDLE", NodeStatus::IDLE)
      .value("RUNNING", NodeStatus::RUNNING)
      .value("SUCCESS", NodeStatus::SUCCESS)
      .value("FAILURE", NodeStatus::FAILURE)
      .value("SKIPPED", NodeStatus::SKIPPED)
      .export_values();

  py::class_<bt::Blackboard, std::shared_ptr<bt::Blackboard>>(bt_module, "Blackboard")
      .def_static("create", [] { return bt::Blackboard::create(); })
      .def(
          "get",
          [](bt::Blackboard& b, const std::string& key, const py::object& default_value) {
            const bt::Any value = b.getAny(key);  // empty when missing or never written
            return value.empty() ? default_value : to_python(value);
          },
          py::arg("key"), py::arg("default") = py::none())
      .def("__getitem__",
           [](bt::Blackboard& b, const std::string& key) {
             const bt::Any value = b.getAny(key);
             if (value.empty()) throw py::key_error(key);
             return to_python(value);
           })
      .def("__setitem__",
           [](bt::Blackboard& b, const std::string& key, const py::handle& value) {
             from_python(value, [&](const auto& v) { b.set(key, v); });
           })
      .def("__contains__",
           [](bt::Blackboard& b, const std::string& key) { return !b.getAny(key).empty(); })
      .def("__delitem__", [](bt::Blackboard& b, const std::string& key) { b.unset(key); })
      .def("keys", &bt::Blackboard::getKeys);

  py::class_<TreeNode, std::unique_ptr<TreeNode, py::nodelete>>(
      bt_module, "TreeNode", "A node of a tree (valid while its tree lives)")
      .def_property_readonly("name", &TreeNode::name)
      .def_property_readonly("path", &TreeNode::fullPath)
      .def_property_readonly("registration_id", &TreeNode::registrationID)
      .def_property_readonly("uid", &TreeNode::UID)
      .def_property_readonly("status", &TreeNode::status)
      .def("get_input", &get_input, py::arg("key"), py::arg("type") = py::none(),
           "The input port's value (literal or blackboard entry); type: None, bool, int, float "
           "or str. KeyError when it cannot be read.")
      .def(
          "set_output",
          [](TreeNode& node, const std::string& key, const py::handle& value) {
            bt::Expected<bool> r = bt::Expected<bool>::failure("");
            from_python(value, [&](const auto& v) { r = node.setOutput(key, v); });
            if (!r) throw py::key_error(r.error());
          },
          py::arg("key"), py::arg("value"))
      .def("emit_wake_up_signal", &TreeNode::emitWakeUpSignal);

  py::class_<bt::Tree>(bt_module, "Tree")
      .def("tick_once", [](bt::Tree& t) { return ticking([&] { return t.tickOnce(); }); })
      .def("tick_exactly_once",
           [](bt::Tree& t) { return ticking([&] { return t.tickExactlyOnce(); }); })
      .def(
          "tick_while_running",
          [](bt::Tree& t, double period_ms) {
            return ticking([&] {
              return t.tickWhileRunning(
                  std::chrono::milliseconds(static_cast<long long>(period_ms)));
            });
          },
          py::arg("period_ms") = 10.0)
      .def("halt",
           [](bt::Tree& t) {
             py::gil_scoped_release release;
             t.haltTree();
           })
      .def_property_readonly("blackboard", &bt::Tree::rootBlackboard)
      .def_property_readonly("root", &bt::Tree::rootNode,
                             py::return_value_policy::reference_internal)
      .def("nodes", &bt::Tree::nodes, py::return_value_policy::reference_internal)
      .def("to_xml", [](const bt::Tree& t) { return bt::writeTreeToXML(t, false, false); });

  py::class_<bt::BehaviorTreeFactory>(bt_module, "Factory",
                                      "Registers node types (built-ins included) and builds trees")
      .def(py::init<>())
      .def(
          "register_action",
          [](bt::BehaviorTreeFactory& f, const std::string& id, py::function fn,
             const py::object& inputs, const std::vector<std::string>& outputs) {
            f.registerSimpleAction(id, python_tick(std::move(fn)), make_ports(inputs, outputs));
          },
          py::arg("id"), py::arg("tick"), py::arg("inputs") = py::none(),
          py::arg("outputs") = std::vector<std::string>{},
          "tick(node) -> NodeStatus | bool; inputs: names or {name: default}.")
      .def(
          "register_condition",
          [](bt::BehaviorTreeFactory& f, const std::string& id, py::function fn,
             const py::object& inputs, const std::vector<std::string>& outputs) {
            f.registerSimpleCondition(id, python_tick(std::move(fn)), make_ports(inputs, outputs));
          },
          py::arg("id"), py::arg("tick"), py::arg("inputs") = py::none(),
          py::arg("outputs") = std::vector<std::string>{})
      .def(
          "register_stateful_action",
          [](bt::BehaviorTreeFactory& f, const std::string& id, py::object cls,
             const py::object& inputs, const std::vector<std::string>& outputs) {
            bt::TreeNodeManifest manifest;
            manifest.type = bt::NodeType::ACTION;
            manifest.registration_ID = id;
            manifest.ports = make_ports(inputs, outputs);
            PyRef c = hold(std::move(cls));
            f.registerBuilder(
                std::move(manifest), [c](const std::string& name, const bt::NodeConfig& config) {
                  return std::unique_ptr<TreeNode>(new PythonStatefulNode(name, config, c));
                });
          },
          py::arg("id"), py::arg("cls"), py::arg("inputs") = py::none(),
          py::arg("outputs") = std::vector<std::string>{},
          "cls() is made per node; its on_start(node) / on_running(node) return a status, "
          "on_halted(node) is optional.")
      .def("register_scripting_enum", &bt::BehaviorTreeFactory::registerScriptingEnum)
      .def("register_tree_from_file", &bt::BehaviorTreeFactory::registerBehaviorTreeFromFile,
           py::arg("path"))
      .def("register_tree_from_text", &bt::BehaviorTreeFactory::registerBehaviorTreeFromText,
           py::arg("xml"))
      .def("registered_trees", &bt::BehaviorTreeFactory::registeredBehaviorTrees)
      .def("create_tree", &bt::BehaviorTreeFactory::createTree, py::arg("id") = "",
           py::arg("blackboard") = nullptr, py::keep_alive<0, 1>())
      .def("create_tree_from_file", &bt::BehaviorTreeFactory::createTreeFromFile, py::arg("path"),
           py::arg("blackboard") = nullptr, py::keep_alive<0, 1>())
      .def("create_tree_from_text", &bt::BehaviorTreeFactory::createTreeFromText, py::arg("xml"),
           py::arg("blackboard") = nullptr, py::keep_alive<0, 1>())
      .def(
          "nodes_model_xml",
          [](const bt::BehaviorTreeFactory& f, bool builtin) {
            return bt::writeTreeNodesModelXML(f, builtin);
          },
          py::arg("include_builtin") = false);
}

}  // namespace airet::python
