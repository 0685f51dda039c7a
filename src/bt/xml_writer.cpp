// TreeNodesModel export and the instantiated tree as XML (Groot2 / .btlog header).
#include <tinyxml2.h>

#include <chrono>
#include <cstdlib>
#include <memory>
#include <set>
#include <string_view>
#include <vector>

#include "airet/bt/factory.hpp"
#include "builtin_nodes.hpp"
#include "demangle.hpp"

namespace airet::bt {
namespace {

// A port type as BT.CPP's demangle() names it in a model (no attribute for void): std::string,
// std::string_view and the std::chrono durations by their short names, the types that stand for
// BT.CPP's own under their BT:: names, anything else demangled (so a custom type reads as written).
std::string modelTypeName(std::type_index type) {
  static const std::vector<std::pair<std::type_index, const char*>> names = {
      {typeid(std::string), "std::string"},
      {typeid(std::string_view), "std::string_view"},
      {typeid(std::chrono::seconds), "std::chrono::seconds"},
      {typeid(std::chrono::milliseconds), "std::chrono::milliseconds"},
      {typeid(std::chrono::microseconds), "std::chrono::microseconds"},
      {typeid(AnyTypeAllowed), "BT::AnyTypeAllowed"},
      {typeid(Any), "BT::Any"},
      {typeid(NodeStatus), "BT::NodeStatus"},
      {typeid(NodeType), "BT::NodeType"},
      {typeid(PortDirection), "BT::PortDirection"},
  };
  for (const auto& [t, n] : names)
    if (t == type) return n;
  return detail::demangled_name(type);
}

void addPort(tinyxml2::XMLDocument& doc, tinyxml2::XMLElement* el, const std::string& name,
             const PortInfo& info) {
  const char* tag = info.direction() == PortDirection::INPUT    ? "input_port"
                    : info.direction() == PortDirection::OUTPUT ? "output_port"
                                                                : "inout_port";
  auto* p = doc.NewElement(tag);
  p->SetAttribute("name", name.c_str());
  if (info.type() != typeid(void)) p->SetAttribute("type", modelTypeName(info.type()).c_str());
  if (info.hasDefault()) p->SetAttribute("default", info.defaultValueString().c_str());
  if (!info.description().empty()) p->SetText(info.description().c_str());
  el->InsertEndChild(p);
}

void addModel(tinyxml2::XMLDocument& doc, tinyxml2::XMLElement* models, const TreeNodeManifest& m) {
  auto* el = doc.NewElement(toStr(m.type));
  el->SetAttribute("ID", m.registration_ID.c_str());
  // The recorded order first (BT.CPP's, for the built-ins), then the rest alphabetically.
  std::set<std::string> written;
  for (const auto& name : m.port_order) {
    auto it = m.ports.find(name);
    if (it != m.ports.end() && written.insert(name).second) addPort(doc, el, name, it->second);
  }
  for (const auto& [name, info] : m.ports)
    if (!written.count(name)) addPort(doc, el, name, info);
  if (!m.metadata.empty()) {
    auto* fields = doc.NewElement("MetadataFields");
    for (const auto& [k, v] : m.metadata) {
      auto* md = doc.NewElement("Metadata");
      md->SetAttribute(k.c_str(), v.c_str());
      fields->InsertEndChild(md);
    }
    el->InsertEndChild(fields);
  }
  models->InsertEndChild(el);
}

std::string print(tinyxml2::XMLDocument& doc) {
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  return printer.CStr();
}

void addNode(tinyxml2::XMLDocument& doc, tinyxml2::XMLElement* parent, const TreeNode* node,
             bool metadata) {
  const bool is_subtree = node->type() == NodeType::SUBTREE;
  auto* el = doc.NewElement(is_subtree ? "SubTree" : node->registrationID().c_str());
  if (is_subtree)
    el->SetAttribute("ID", static_cast<const SubTreeNode*>(node)->subtreeID().c_str());
  // An unnamed SubTree's name is its tree ID: writing it would name it (and change its path).
  const std::string& implicit_name =
      is_subtree ? static_cast<const SubTreeNode*>(node)->subtreeID() : node->registrationID();
  if (node->name() != implicit_name) el->SetAttribute("name", node->name().c_str());
  if (metadata) el->SetAttribute("_uid", node->UID());
  if (is_subtree && metadata) el->SetAttribute("_fullpath", node->fullPath().c_str());
  std::map<std::string, std::string> ports(node->config().input_ports.begin(),
                                           node->config().input_ports.end());
  for (const auto& [k, v] : node->config().output_ports) ports[k] = v;
  for (const auto& [k, v] : ports) el->SetAttribute(k.c_str(), v.c_str());
  for (const auto& [c, s] : node->config().pre_conditions) el->SetAttribute(toStr(c), s.c_str());
  for (const auto& [c, s] : node->config().post_conditions) el->SetAttribute(toStr(c), s.c_str());
  parent->InsertEndChild(el);
  if (is_subtree) return;  // the subtree is written as its own <BehaviorTree>
  if (auto* c = dynamic_cast<const ControlNode*>(node)) {
    for (auto* child : c->children()) addNode(doc, el, child, metadata);
  } else if (auto* d = dynamic_cast<const DecoratorNode*>(node)) {
    if (d->child()) addNode(doc, el, d->child(), metadata);
  }
}

}  // namespace

std::string writeTreeNodesModelXML(const BehaviorTreeFactory& factory, bool include_builtin) {
  tinyxml2::XMLDocument doc;
  auto* root = doc.NewElement("root");
  root->SetAttribute("BTCPP_format", "4");
  doc.InsertFirstChild(root);
  auto* models = doc.NewElement("TreeNodesModel");
  root->InsertEndChild(models);
  for (const auto& [id, m] : factory.manifests()) {
    if (!include_builtin && factory.builtinNodes().count(id)) continue;
    addModel(doc, models, m);
  }
  for (const auto& [id, m] : factory.subtreeModels()) addModel(doc, models, m);
  return print(doc);
}

std::string writeTreeToXML(const Tree& tree, bool add_metadata, bool add_builtin_models) {
  tinyxml2::XMLDocument doc;
  auto* root = doc.NewElement("root");
  root->SetAttribute("BTCPP_format", "4");
  doc.InsertFirstChild(root);
  std::set<std::string> written;
  for (const auto& sub : tree.subtrees()) {
    if (!add_metadata && !written.insert(sub->tree_ID).second) continue;
    auto* bt = doc.NewElement("BehaviorTree");
    bt->SetAttribute("ID", sub->tree_ID.c_str());
    if (add_metadata) bt->SetAttribute("_fullpath", sub->instance_name.c_str());
    root->InsertEndChild(bt);
    if (!sub->nodes.empty()) addNode(doc, bt, sub->nodes.front(), add_metadata);
  }
  auto* models = doc.NewElement("TreeNodesModel");
  root->InsertEndChild(models);
  BehaviorTreeFactory builtin_factory;
  for (const auto& [id, m] : tree.manifests()) {
    if (!add_builtin_models && builtin_factory.builtinNodes().count(id)) continue;
    addModel(doc, models, m);
  }
  return print(doc);
}

}  // namespace airet::bt
