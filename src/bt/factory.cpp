// BehaviorTreeFactory and the XML loader: documents, includes, TreeNodesModel, validation with
// FILE:LINE messages, and instantiation of trees with SubTree blackboards and remapping.
#include "airet/bt/factory.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <fstream>
#include <iostream>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>
#include <thread>

#include "builtin_nodes.hpp"

namespace airet::bt {

namespace {
struct LoadedTree {
  std::string file;
  std::shared_ptr<tinyxml2::XMLDocument> doc;
  const tinyxml2::XMLElement* element;
};

const char* const kPreAttrs[] = {"_failureIf", "_successIf", "_skipIf", "_while"};
const char* const kPostAttrs[] = {"_onHalted", "_onFailure", "_onSuccess", "_post"};

bool isReservedAttribute(const std::string& name) {
  if (name == "name" || name == "ID" || name == "_autoremap") return true;
  for (auto* a : kPreAttrs)
    if (name == a) return true;
  for (auto* a : kPostAttrs)
    if (name == a) return true;
  return false;
}
bool isAllowedPortName(const std::string& name) {
  if (name.empty() || name == "name" || name == "ID") return false;
  return std::isalpha(static_cast<unsigned char>(name[0])) != 0;
}
// A port name as BT.CPP accepts it in providedPorts() and <TreeNodesModel>: a letter first, no
// whitespace, and not a reserved attribute.
bool isValidPortDeclaration(const std::string& name) {
  if (name == "_autoremap") return true;  // the SubTree model declares it
  if (!isAllowedPortName(name) || isReservedAttribute(name)) return false;
  return std::none_of(name.begin(), name.end(),
                      [](char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; });
}
// What is wrong with a tree or node-model name ("" if nothing): BT.CPP refuses whitespace, control
// characters, < > & " ' / \ : * ? | . and the reserved name Root.
std::string badModelName(const std::string& name) {
  if (name.empty()) return "an empty name";
  if (name == "Root" || name == "root") return "the reserved name \"" + name + "\"";
  for (char c : name) {
    const auto u = static_cast<unsigned char>(c);
    if (std::isspace(u) || std::iscntrl(u) ||
        std::string_view("<>&\"'/\\:*?|.").find(c) != std::string_view::npos)
      return "the name \"" + name + "\", which contains the forbidden character '" +
             std::string(1, c) + "'";
  }
  return "";
}
std::string portDeclarationError(const std::string& node, const std::string& port) {
  return "invalid port name \"" + port + "\" of " + node +
         ": the name of a port must not be `name` or `ID`, must start with a letter and must not "
         "contain spaces";
}
// Node count and nesting depth of one tree with its SubTrees expanded (memoised per tree ID).
struct TreeExtent {
  size_t nodes = 0;
  size_t depth = 0;
};
}  // namespace

struct BehaviorTreeFactory::Impl {
  // The built-ins, registered once per process and shared, read only, by every factory.
  struct Builtins {
    std::map<std::string, NodeBuilder> builders;
    std::shared_ptr<const std::map<std::string, TreeNodeManifest>> manifests;  // never null
    std::set<std::string> ids;
  };
  std::shared_ptr<const Builtins> base;  // null in the factory that registers the built-ins
  // What was registered on this factory (the built-ins themselves in that one factory).
  std::map<std::string, NodeBuilder> builders;
  std::map<std::string, TreeNodeManifest> manifests;
  std::set<std::string> builtins;  // the built-ins' ids in that factory
  // manifests() with the built-ins: made when first asked for.
  mutable std::mutex all_mutex;
  mutable std::optional<std::map<std::string, TreeNodeManifest>> all_manifests;

  const TreeNodeManifest* find_manifest(const std::string& id) const {
    if (auto it = manifests.find(id); it != manifests.end()) return &it->second;
    if (base)
      if (auto it = base->manifests->find(id); it != base->manifests->end()) return &it->second;
    return nullptr;
  }
  const NodeBuilder& builder(const std::string& id) const {
    if (auto it = builders.find(id); it != builders.end()) return it->second;
    if (base) return base->builders.at(id);
    return builders.at(id);  // throws std::out_of_range, as before
  }
  bool has_builder(const std::string& id) const {
    return builders.count(id) != 0 || (base && base->builders.count(id) != 0);
  }
  const std::set<std::string>& builtin_ids() const { return base ? base->ids : builtins; }
  // The manifest of `id` in the tree (its own, else the built-ins'), which outlives its nodes.
  static const TreeNodeManifest& manifest_in(const Tree& tree, const std::string& id) {
    if (auto it = tree.manifests_.find(id); it != tree.manifests_.end()) return it->second;
    if (tree.builtin_manifests_) return tree.builtin_manifests_->at(id);
    return tree.manifests_.at(id);  // throws std::out_of_range, as before
  }
  // A merged map already handed out is made again in place, so that a reference to it sees
  // every registration, as a reference to the factory's own map did.
  void merge_into(std::map<std::string, TreeNodeManifest>& all) const {
    all = *base->manifests;
    for (const auto& [id, m] : manifests) all.insert_or_assign(id, m);
  }
  void registrations_changed() {
    std::lock_guard<std::mutex> lock(all_mutex);
    if (all_manifests) merge_into(*all_manifests);
  }
  const std::map<std::string, TreeNodeManifest>& every_manifest() const {
    if (!base) return manifests;
    std::lock_guard<std::mutex> lock(all_mutex);
    if (!all_manifests) merge_into(all_manifests.emplace());
    return *all_manifests;
  }
  std::shared_ptr<ScriptingEnums> enums = std::make_shared<ScriptingEnums>();
  std::map<std::string, LoadedTree> trees;
  std::map<std::string, TreeNodeManifest> subtree_models;
  std::vector<std::shared_ptr<tinyxml2::XMLDocument>> docs;
  std::string main_tree;
  std::string main_file;  // where main_tree_to_execute was read (for messages)
  int main_line = 0;
  std::string last_file = "<text>";  // the last document read, and the line of its <root>
  int last_root_line = 0;
  int unnamed_trees = 0;  // <BehaviorTree> without ID get BT.CPP's names BehaviorTree_N
  size_t max_nodes = BehaviorTreeFactory::kDefaultMaxTreeNodes;
  size_t max_depth = BehaviorTreeFactory::kDefaultMaxTreeDepth;

  [[noreturn]] static void fail(const std::string& file, int line, const std::string& what) {
    throw RuntimeError(file + ":" + std::to_string(line) + ": " + what);
  }

  void loadDocument(const std::string& text, const std::string& file,
                    std::vector<std::string>& stack);
  void loadModels(const tinyxml2::XMLElement* models, const std::string& file);
  void validate(const std::string& tree_id);
  TreeExtent measure(const std::string& tree_id, size_t base_depth, std::vector<std::string>& stack,
                     std::map<std::string, TreeExtent>& memo);
  void validateNode(const tinyxml2::XMLElement* el, const std::string& file);
  Tree instantiate(const std::string& id, Blackboard::Ptr bb);
  void createSubtree(Tree& tree, const std::string& tree_id, const std::string& path,
                     const Blackboard::Ptr& bb, TreeNode* parent);
  TreeNode* createNode(Tree& tree, Tree::Subtree& subtree, const tinyxml2::XMLElement* el,
                       const std::string& file, const std::string& prefix, TreeNode* parent);
  std::string nodeID(const tinyxml2::XMLElement* el, const std::string& file) const;
};

static std::string readFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw RuntimeError(path.string() + ":0: cannot open file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void BehaviorTreeFactory::Impl::loadDocument(const std::string& text, const std::string& file,
                                             std::vector<std::string>& stack) {
  auto doc = std::make_shared<tinyxml2::XMLDocument>();
  if (doc->Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS)
    fail(file, doc->ErrorLineNum(), std::string("malformed XML: ") + doc->ErrorStr());
  docs.push_back(doc);
  const tinyxml2::XMLElement* root = doc->RootElement();
  if (!root) fail(file, 1, "the document has no root element");
  if (std::string(root->Name()) != "root")
    fail(file, root->GetLineNum(),
         "the root element must be <root>, found <" + std::string(root->Name()) + ">");
  if (const char* format = root->Attribute("BTCPP_format")) {
    if (std::string(format) != "4")
      fail(file, root->GetLineNum(),
           "BTCPP_format=\"" + std::string(format) + "\" is not supported (only 4)");
  }
  const std::filesystem::path dir = file == "<text>" ? std::filesystem::current_path()
                                                     : std::filesystem::path(file).parent_path();
  const tinyxml2::XMLElement* models_seen = nullptr;
  for (auto* el = root->FirstChildElement(); el; el = el->NextSiblingElement()) {
    const std::string name = el->Name();
    if (name == "include") {
      if (el->Attribute("ros_pkg"))
        fail(file, el->GetLineNum(), "<include ros_pkg=…> needs ROS, which is not available");
      const char* path = el->Attribute("path");
      if (!path) fail(file, el->GetLineNum(), "<include> without attribute [path]");
      if (!*path) fail(file, el->GetLineNum(), "<include path=\"\"> names no file");
      std::filesystem::path p(path);
      if (p.is_relative()) p = dir / p;
      std::error_code ec;
      auto canonical = std::filesystem::weakly_canonical(p, ec);
      const std::string key = ec ? p.string() : canonical.string();
      if (std::find(stack.begin(), stack.end(), key) != stack.end())
        fail(file, el->GetLineNum(), "cyclic <include> of " + key);
      std::ifstream probe(key);
      if (!probe || !std::filesystem::is_regular_file(key, ec))
        fail(file, el->GetLineNum(), "cannot open included file " + p.string());
      stack.push_back(key);
      loadDocument(readFile(key), key, stack);
      stack.pop_back();
    } else if (name == "BehaviorTree") {
      std::string id = el->Attribute("ID") ? el->Attribute("ID") : "";
      if (!el->Attribute("ID")) {
        // BT.CPP's most common form in its tests: a document whose only element is one tree
        // without ID (it is named BehaviorTree_N). As BT.CPP's VerifyXML, any other element
        // under <root> (a tree, <include>, <TreeNodesModel>) makes the ID mandatory.
        int count = 0;
        for (auto* t = root->FirstChildElement(); t; t = t->NextSiblingElement()) ++count;
        if (count != 1)
          fail(file, el->GetLineNum(),
               "<BehaviorTree> without attribute [ID] in a document with other elements");
        id = "BehaviorTree_" + std::to_string(unnamed_trees++);
        std::cerr << file << ":" << el->GetLineNum()
                  << ": warning: <BehaviorTree> without attribute [ID], loaded as \"" << id
                  << "\"\n";
      } else if (const std::string bad = badModelName(id); !bad.empty()) {
        fail(file, el->GetLineNum(), "<BehaviorTree ID>: " + bad);
      }
      if (trees.count(id))
        fail(file, el->GetLineNum(), "duplicate <BehaviorTree ID=\"" + std::string(id) + "\">");
      int children = 0;
      for (auto* c = el->FirstChildElement(); c; c = c->NextSiblingElement()) ++children;
      if (children != 1)
        fail(file, el->GetLineNum(), "The tag <BehaviorTree> must have exactly 1 child");
      trees[id] = LoadedTree{file, doc, el};
    } else if (name == "TreeNodesModel") {
      if (models_seen) fail(file, el->GetLineNum(), "more than one <TreeNodesModel>");
      models_seen = el;
      loadModels(el, file);
    } else {
      fail(file, el->GetLineNum(), "unexpected element <" + name + "> in <root>");
    }
  }
  last_file = file;
  last_root_line = root->GetLineNum();
  if (const char* main = root->Attribute("main_tree_to_execute")) {
    main_tree = main;
    main_file = file;
    main_line = root->GetLineNum();
  }
}

void BehaviorTreeFactory::Impl::loadModels(const tinyxml2::XMLElement* models,
                                           const std::string& file) {
  for (auto* el = models->FirstChildElement(); el; el = el->NextSiblingElement()) {
    const std::string kind = el->Name();
    const char* id = el->Attribute("ID");
    if (!id) fail(file, el->GetLineNum(), "<" + kind + "> in <TreeNodesModel> without [ID]");
    if (const std::string bad = badModelName(id); !bad.empty())
      fail(file, el->GetLineNum(), "<" + kind + " ID> in <TreeNodesModel>: " + bad);
    TreeNodeManifest m;
    m.registration_ID = id;
    try {
      m.type = convertFromString<NodeType>(kind);
    } catch (const std::exception&) {
      fail(file, el->GetLineNum(), "unknown node kind <" + kind + "> in <TreeNodesModel>");
    }
    if (const char* d = el->Attribute("description")) m.description = d;
    for (auto* p = el->FirstChildElement(); p; p = p->NextSiblingElement()) {
      const std::string pk = p->Name();
      PortDirection dir;
      if (pk == "input_port")
        dir = PortDirection::INPUT;
      else if (pk == "output_port")
        dir = PortDirection::OUTPUT;
      else if (pk == "inout_port")
        dir = PortDirection::INOUT;
      else if (pk == "MetadataFields") {
        for (auto* md = p->FirstChildElement(); md; md = md->NextSiblingElement())
          for (auto* a = md->FirstAttribute(); a; a = a->Next())
            m.metadata.emplace_back(a->Name(), a->Value());
        continue;
      } else {
        continue;  // Groot2 may add elements we do not need
      }
      const char* pname = p->Attribute("name");
      if (!pname) fail(file, p->GetLineNum(), "<" + pk + "> without [name]");
      if (!isValidPortDeclaration(pname))
        fail(file, p->GetLineNum(), portDeclarationError(id, pname));
      PortInfo info(dir);
      if (const char* def = p->Attribute("default")) info.setDefault(def);
      if (const char* txt = p->GetText()) info.setDescription(txt);
      m.ports.emplace(pname, info);
    }
    if (m.type == NodeType::SUBTREE) subtree_models[id] = m;
    // Models of nodes registered in C++ are informative only: the C++ ports win.
  }
}

std::string BehaviorTreeFactory::Impl::nodeID(const tinyxml2::XMLElement* el,
                                              const std::string& file) const {
  const std::string tag = el->Name();
  if (tag == "Action" || tag == "Condition" || tag == "Control" || tag == "Decorator") {
    const char* id = el->Attribute("ID");
    if (!id || !*id) fail(file, el->GetLineNum(), "<" + tag + "> requires the attribute [ID]");
    return id;
  }
  if (tag == "SubTree") return "SubTree";
  if (el->Attribute("ID"))
    fail(file, el->GetLineNum(),
         "<" + tag + ">: the attribute [ID] is not allowed in the compact form");
  return tag;
}

void BehaviorTreeFactory::Impl::validateNode(const tinyxml2::XMLElement* el,
                                             const std::string& file) {
  const std::string tag = el->Name();
  const int line = el->GetLineNum();
  const std::string id = nodeID(el, file);
  size_t children = 0;
  for (auto* c = el->FirstChildElement(); c; c = c->NextSiblingElement()) ++children;
  if (id == "SubTree") {
    const char* sid = el->Attribute("ID");
    if (!sid || !*sid) fail(file, line, "<SubTree> requires the attribute [ID]");
    if (children != 0)
      fail(file, line, "<SubTree ID=\"" + std::string(sid) + "\"> must not have children");
    if (!trees.count(sid))
      fail(file, line,
           "SubTree \"" + std::string(sid) + "\" does not exist (no <BehaviorTree ID=\"" + sid +
               "\">)");
    if (const char* ar = el->Attribute("_autoremap")) {
      try {
        convertFromString<bool>(ar);
      } catch (const std::exception&) {
        fail(file, line, "_autoremap must be true or false");
      }
    }
    return;
  }
  const TreeNodeManifest* found = find_manifest(id);
  if (found == nullptr) fail(file, line, "unknown node ID \"" + id + "\"");
  const TreeNodeManifest& m = *found;
  // As in BT.CPP, the element of an explicit form (<Condition ID="AlwaysSuccess"/>) does not
  // have to match the registered kind: the ID decides.
  size_t lo = 0, hi = 0;
  if (builtinChildCount(id, lo, hi)) {
    if (children < lo || (hi && children > hi))
      fail(file, line,
           id + " must have " +
               (hi == lo ? std::to_string(lo)
                         : std::to_string(lo) + (hi ? ".." + std::to_string(hi) : " or more")) +
               " children, it has " + std::to_string(children));
  } else if (m.type == NodeType::CONTROL) {
    if (children == 0) fail(file, line, "the Control node " + id + " must have at least 1 child");
  } else if (m.type == NodeType::DECORATOR) {
    if (children != 1)
      fail(
          file, line,
          "the Decorator " + id + " must have exactly 1 child, it has " + std::to_string(children));
  } else if (children != 0) {
    fail(file, line, "the " + std::string(toStr(m.type)) + " " + id + " must not have children");
  }
  for (auto* a = el->FirstAttribute(); a; a = a->Next()) {
    const std::string an = a->Name();
    if (isReservedAttribute(an)) continue;
    if (!isAllowedPortName(an)) {
      if (an.empty() || an[0] != '_')
        fail(file, line,
             "invalid port name \"" + an + "\" in node " + id + " (must start with a letter)");
      continue;  // unknown "_x" attributes are metadata (e.g. Groot2's _uid)
    }
    auto p = m.ports.find(an);
    if (p == m.ports.end())
      fail(file, line, "node " + id + " has no port \"" + an + "\" (possible typo?)");
    const std::string value = a->Value();
    if (isBlackboardPointer(value) || value == "{=}") continue;
    if (p->second.direction() == PortDirection::OUTPUT)
      fail(file, line,
           "output port \"" + an + "\" of " + id + " must point to a blackboard entry {…}");
    // An empty literal means the default; without one it must convert (an empty queue does).
    if (value.empty() && p->second.converter() && !p->second.hasDefault()) {
      try {
        p->second.converter()(value);
      } catch (const std::exception&) {
        fail(file, line, "port \"" + an + "\" of " + id + " is empty and has no default value");
      }
    }
    if (p->second.converter() && !value.empty()) {
      try {
        p->second.converter()(value);
      } catch (const std::exception& e) {
        fail(file, line, "port \"" + an + "\" of " + id + ": " + e.what());
      }
    }
    if ((id == "Script" || id == "ScriptCondition") && an == "code") {
      auto s = parseScript(value);
      if (!s) fail(file, line, id + ": " + s.error());
    }
    if (id == "Precondition" && an == "if") {
      auto s = parseScript(value);
      if (!s) fail(file, line, "Precondition: " + s.error());
    }
  }
  for (auto* list : {&kPreAttrs, &kPostAttrs})
    for (const char* an : *list)
      if (const char* code = el->Attribute(an)) {
        auto s = parseScript(code);
        if (!s) fail(file, line, std::string(an) + ": " + s.error());
      }
  for (auto* c = el->FirstChildElement(); c; c = c->NextSiblingElement()) validateNode(c, file);
}

void BehaviorTreeFactory::Impl::validate(const std::string& tree_id) {
  const auto& t = trees.at(tree_id);
  validateNode(t.element->FirstChildElement(), t.file);
}

// Validates tree `tree_id` (whose root sits at depth base_depth + 1) and the trees it calls, and
// returns its extent. The recursion goes one level per SubTree and stops at max_depth; node counts
// saturate at max_nodes + 1, so exponential fan-outs are refused without being expanded.
TreeExtent BehaviorTreeFactory::Impl::measure(const std::string& tree_id, size_t base_depth,
                                              std::vector<std::string>& stack,
                                              std::map<std::string, TreeExtent>& memo) {
  const auto& t = trees.at(tree_id);
  if (std::find(stack.begin(), stack.end(), tree_id) != stack.end())
    fail(t.file, t.element->GetLineNum(), "recursive SubTree \"" + tree_id + "\"");
  if (auto known = memo.find(tree_id); known != memo.end()) return known->second;
  validate(tree_id);
  stack.push_back(tree_id);
  TreeExtent extent;
  std::function<void(const tinyxml2::XMLElement*, size_t)> walk = [&](const tinyxml2::XMLElement* e,
                                                                      size_t depth) {
    if (base_depth + depth > max_depth)
      fail(t.file, e->GetLineNum(),
           "the tree nests deeper than " + std::to_string(max_depth) +
               " nodes (SubTrees included; maximum)");
    extent.depth = std::max(extent.depth, depth);
    extent.nodes = std::min(extent.nodes + 1, max_nodes + 1);
    if (std::string(e->Name()) == "SubTree") {
      const TreeExtent child = measure(e->Attribute("ID"), base_depth + depth, stack, memo);
      if (base_depth + depth + child.depth > max_depth)
        fail(t.file, e->GetLineNum(),
             "the tree nests deeper than " + std::to_string(max_depth) +
                 " nodes (SubTrees included; maximum)");
      extent.depth = std::max(extent.depth, depth + child.depth);
      extent.nodes = std::min(extent.nodes + child.nodes, max_nodes + 1);
    }
    if (extent.nodes > max_nodes)
      fail(t.file, e->GetLineNum(),
           "the tree would have more than " + std::to_string(max_nodes) +
               " nodes with its SubTrees expanded (maximum)");
    for (auto* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) walk(c, depth + 1);
  };
  walk(t.element->FirstChildElement(), 1);
  stack.pop_back();
  memo[tree_id] = extent;
  return extent;
}

TreeNode* BehaviorTreeFactory::Impl::createNode(Tree& tree, Tree::Subtree& subtree,
                                                const tinyxml2::XMLElement* el,
                                                const std::string& file, const std::string& prefix,
                                                TreeNode* parent) {
  const std::string id = nodeID(el, file);
  const int line = el->GetLineNum();
  std::string instance_name = el->Attribute("name") ? el->Attribute("name") : id;
  if (id == "SubTree" && !el->Attribute("name")) instance_name = el->Attribute("ID");
  const TreeNodeManifest& m = manifest_in(tree, id);
  if (tree.owned_.size() >= max_nodes)
    fail(file, line, "the tree has more than " + std::to_string(max_nodes) + " nodes (maximum)");
  NodeConfig config;
  config.blackboard = subtree.blackboard;
  config.enums = enums;
  config.manifest = &m;
  config.uid = tree.next_uid_++;
  config.path = prefix + instance_name;
  // An unnamed SubTree's path is BT.CPP's ID::uid, unique per instance (Groot2, .btlog).
  if (id == "SubTree" && !el->Attribute("name"))
    config.path = prefix + instance_name + "::" + std::to_string(config.uid);
  for (size_t i = 0; i < 4; ++i) {
    if (const char* s = el->Attribute(kPreAttrs[i]))
      config.pre_conditions[static_cast<PreCond>(i)] = s;
    if (const char* s = el->Attribute(kPostAttrs[i]))
      config.post_conditions[static_cast<PostCond>(i)] = s;
  }
  std::map<std::string, std::string> remap;
  for (auto* a = el->FirstAttribute(); a; a = a->Next())
    if (isAllowedPortName(a->Name())) remap[a->Name()] = a->Value();

  std::unique_ptr<TreeNode> node;
  try {
    if (id == "SubTree") {
      for (auto& [k, v] : remap) config.input_ports[k] = v;
      node = builder(id)(instance_name, config);
      static_cast<SubTreeNode*>(node.get())->setSubtreeID(el->Attribute("ID"));
    } else {
      for (const auto& [port_name, info] : m.ports) {
        auto it = remap.find(port_name);
        if (it == remap.end()) continue;
        std::string_view key;
        std::string bb_key;
        if (it->second == "{=}" || it->second == "=")
          bb_key = port_name;
        else if (isBlackboardPointer(it->second, &key))
          bb_key = std::string(key);
        else
          continue;
        if (auto* prev = subtree.blackboard->entryInfo(bb_key)) {
          if (prev->isStronglyTyped() && info.isStronglyTyped() && prev->type() != info.type() &&
              prev->type() != typeid(std::string))
            fail(file, line,
                 "the port [" + bb_key + "] was initially created with type [" + prev->typeName() +
                     "] and, later type [" + info.typeName() + "] was used somewhere else");
        } else {
          subtree.blackboard->createEntry(bb_key, info);
        }
      }
      for (const auto& [k, v] : remap) {
        const auto& info = m.ports.at(k);
        // An empty literal of a typed port means its default, as in BT.CPP's getInput().
        if (v.empty() && info.hasDefault() && info.converter() &&
            info.type() != typeid(std::string))
          continue;
        if (info.direction() != PortDirection::OUTPUT) config.input_ports[k] = v;
        if (info.direction() != PortDirection::INPUT) config.output_ports[k] = v;
      }
      for (const auto& [k, info] : m.ports) {
        if (!info.hasDefault()) continue;
        if (info.direction() != PortDirection::OUTPUT && !config.input_ports.count(k))
          config.input_ports[k] = info.defaultValueString();
        if (info.direction() != PortDirection::INPUT && !config.output_ports.count(k) &&
            isBlackboardPointer(info.defaultValueString()))
          config.output_ports[k] = info.defaultValueString();
      }
      node = builder(id)(instance_name, config);
    }
    node->setRegistrationID(id);
    node->setContext(tree.context_);
    node->compileConditions();
  } catch (const RuntimeError& e) {
    const std::string what = e.what();
    if (what.rfind(file + ":", 0) == 0) throw;
    fail(file, line, id + ": " + what);
  } catch (const std::exception& e) {
    fail(file, line, id + ": " + e.what());
  }
  TreeNode* raw = node.get();
  tree.owned_.push_back(std::move(node));
  subtree.nodes.push_back(raw);
  if (parent) {
    if (auto* c = dynamic_cast<ControlNode*>(parent))
      c->addChild(raw);
    else if (auto* d = dynamic_cast<DecoratorNode*>(parent))
      d->setChild(raw);
  }
  if (id == "SubTree") {
    const std::string sid = el->Attribute("ID");
    auto child_bb = Blackboard::create(subtree.blackboard);
    std::map<std::string, std::string> sub_remap;
    bool autoremap = false;
    for (auto* a = el->FirstAttribute(); a; a = a->Next()) {
      const std::string an = a->Name();
      std::string av = a->Value();
      if (av == "{=}") av = "{" + an + "}";
      if (an == "_autoremap") {
        autoremap = convertFromString<bool>(av);
        child_bb->enableAutoRemapping(autoremap);
        continue;
      }
      if (!isAllowedPortName(an)) continue;
      sub_remap[an] = av;
    }
    if (auto sm = subtree_models.find(sid); sm != subtree_models.end()) {
      for (const auto& [pn, info] : sm->second.ports) {
        if (sub_remap.count(pn) || autoremap) continue;
        if (!info.hasDefault() || info.defaultValueString().empty())
          fail(file, line,
               "In the <TreeNodesModel> the <SubTree ID=\"" + sid +
                   "\"> is defining a mandatory port called [" + pn +
                   "], but you are not remapping it.");
        sub_remap[pn] = info.defaultValueString();
      }
    }
    for (const auto& [an, av] : sub_remap) {
      std::string_view key;
      if (isBlackboardPointer(av, &key)) {
        child_bb->addSubtreeRemapping(an, std::string(key));
      } else {
        // A constant goes into the child blackboard itself, typed int, int64, double or string.
        child_bb->enableAutoRemapping(false);
        try {
          const int64_t v = convertFromString<int64_t>(av);
          if (v >= std::numeric_limits<int>::min() && v <= std::numeric_limits<int>::max())
            child_bb->set(an, static_cast<int>(v));
          else
            child_bb->set(an, v);
        } catch (const std::exception&) {
          try {
            child_bb->set(an, convertFromString<double>(av));
          } catch (const std::exception&) {
            child_bb->set(an, av);
          }
        }
        child_bb->enableAutoRemapping(autoremap);
      }
    }
    const std::string& path = raw->fullPath();
    for (const auto& existing : tree.subtrees_)
      if (existing->instance_name == path)
        fail(file, line,
             "Duplicate SubTree path \"" + path +
                 "\": SubTrees of one tree need different names (or none)");
    createSubtree(tree, sid, path, child_bb, raw);
  } else {
    for (auto* c = el->FirstChildElement(); c; c = c->NextSiblingElement())
      createNode(tree, subtree, c, file, prefix, raw);
  }
  return raw;
}

void BehaviorTreeFactory::Impl::createSubtree(Tree& tree, const std::string& tree_id,
                                              const std::string& path, const Blackboard::Ptr& bb,
                                              TreeNode* parent) {
  auto subtree = std::make_shared<Tree::Subtree>();
  subtree->blackboard = bb;
  subtree->instance_name = path;
  subtree->tree_ID = tree_id;
  tree.subtrees_.push_back(subtree);
  const auto& t = trees.at(tree_id);
  createNode(tree, *subtree, t.element->FirstChildElement(), t.file, path.empty() ? "" : path + "/",
             parent);
}

Tree BehaviorTreeFactory::Impl::instantiate(const std::string& requested, Blackboard::Ptr bb) {
  std::string id = requested;
  if (id.empty()) id = main_tree;
  if (id.empty()) {
    if (trees.size() == 1)
      id = trees.begin()->first;
    else if (trees.empty())
      fail(last_file, last_root_line, "no <BehaviorTree> has been registered");
    else
      fail(last_file, last_root_line,
           "[main_tree_to_execute] was not specified correctly (the document has several trees)");
  }
  auto it = trees.find(id);
  if (it == trees.end()) {
    if (requested.empty() || requested == main_tree)
      fail(main_file, main_line, "main_tree_to_execute=\"" + id + "\" names no <BehaviorTree>");
    fail(last_file, last_root_line, "no <BehaviorTree ID=\"" + id + "\">");
  }
  // Validate every tree reachable from the root, and bound its size and depth, before creating
  // anything: instantiation is then finite and its recursion shallow.
  std::vector<std::string> stack;
  std::map<std::string, TreeExtent> memo;
  measure(id, 0, stack, memo);
  Tree tree;
  if (base) tree.builtin_manifests_ = base->manifests;
  tree.manifests_ = manifests;
  if (!bb) bb = Blackboard::create();
  createSubtree(tree, id, "", bb, nullptr);
  return tree;
}

namespace {
// Set while the one factory that registers the built-ins itself is being made.
thread_local bool registering_builtins = false;
}  // namespace

// The built-ins are registered once per process; every factory shares them, read only, and
// keeps what is registered on it apart (a mission makes a factory per trial).
BehaviorTreeFactory::BehaviorTreeFactory() : impl_(std::make_unique<Impl>()) {
  if (registering_builtins) {
    registerBuiltinNodes(*this);
    for (const auto& [id, m] : impl_->manifests) impl_->builtins.insert(id);
    return;
  }
  static const std::shared_ptr<const Impl::Builtins> builtins = [] {
    struct Registering {
      Registering() { registering_builtins = true; }
      ~Registering() { registering_builtins = false; }
      Registering(const Registering&) = delete;
      Registering& operator=(const Registering&) = delete;
    };
    std::unique_ptr<BehaviorTreeFactory> factory;
    {
      const Registering registering;
      factory = std::make_unique<BehaviorTreeFactory>();
    }
    auto shared = std::make_shared<Impl::Builtins>();
    shared->builders = std::move(factory->impl_->builders);
    shared->manifests = std::make_shared<const std::map<std::string, TreeNodeManifest>>(
        std::move(factory->impl_->manifests));
    shared->ids = std::move(factory->impl_->builtins);
    return std::shared_ptr<const Impl::Builtins>(std::move(shared));
  }();
  impl_->base = builtins;
}
BehaviorTreeFactory::~BehaviorTreeFactory() = default;

void BehaviorTreeFactory::registerBuilder(TreeNodeManifest manifest, NodeBuilder builder) {
  const std::string id = manifest.registration_ID;
  if (impl_->has_builder(id)) throw LogicError("ID [" + id + "] already registered");
  if (const std::string bad = badModelName(id); !bad.empty())
    throw LogicError("cannot register a node with " + bad);
  for (const auto& [port, info] : manifest.ports)
    if (!isValidPortDeclaration(port)) throw LogicError(portDeclarationError(id, port));
  impl_->builders[id] = std::move(builder);
  impl_->manifests[id] = std::move(manifest);
  impl_->registrations_changed();
}

bool BehaviorTreeFactory::unregisterBuilder(const std::string& id) {
  if (impl_->builtin_ids().count(id))
    throw LogicError("You can not remove the builtin node [" + id + "]");
  impl_->manifests.erase(id);
  impl_->registrations_changed();
  return impl_->builders.erase(id) > 0;
}

void BehaviorTreeFactory::registerSimpleAction(const std::string& id, TickFunctor tick,
                                               PortsList ports) {
  TreeNodeManifest m{NodeType::ACTION, id, std::move(ports), {}, {}, {}};
  registerBuilder(std::move(m), [tick](const std::string& name, const NodeConfig& config) {
    return std::unique_ptr<TreeNode>(std::make_unique<SimpleActionNode>(name, config, tick));
  });
}

void BehaviorTreeFactory::registerSimpleCondition(const std::string& id, TickFunctor tick,
                                                  PortsList ports) {
  TreeNodeManifest m{NodeType::CONDITION, id, std::move(ports), {}, {}, {}};
  registerBuilder(std::move(m), [tick](const std::string& name, const NodeConfig& config) {
    return std::unique_ptr<TreeNode>(std::make_unique<SimpleConditionNode>(name, config, tick));
  });
}

void BehaviorTreeFactory::registerScriptingEnum(const std::string& name, int value) {
  (*impl_->enums)[name] = value;
}

void BehaviorTreeFactory::setMaxTreeNodes(size_t max_nodes) {
  impl_->max_nodes = std::clamp<size_t>(max_nodes, 1, kDefaultMaxTreeNodes);
}
size_t BehaviorTreeFactory::maxTreeNodes() const {
  return impl_->max_nodes;
}
void BehaviorTreeFactory::setMaxTreeDepth(size_t max_depth) {
  impl_->max_depth = std::max<size_t>(max_depth, 1);
}
size_t BehaviorTreeFactory::maxTreeDepth() const {
  return impl_->max_depth;
}

void BehaviorTreeFactory::registerBehaviorTreeFromFile(const std::filesystem::path& path) {
  std::error_code ec;
  auto canonical = std::filesystem::weakly_canonical(path, ec);
  const std::string file = ec ? path.string() : canonical.string();
  std::vector<std::string> stack{file};
  impl_->loadDocument(readFile(path), file, stack);
}

void BehaviorTreeFactory::registerBehaviorTreeFromText(const std::string& xml) {
  std::vector<std::string> stack;
  impl_->loadDocument(xml, "<text>", stack);
}

std::vector<std::string> BehaviorTreeFactory::registeredBehaviorTrees() const {
  std::vector<std::string> ids;
  for (const auto& [id, t] : impl_->trees) ids.push_back(id);
  return ids;
}

void BehaviorTreeFactory::clearRegisteredBehaviorTrees() {
  impl_->trees.clear();
  impl_->subtree_models.clear();
  impl_->main_tree.clear();
  impl_->unnamed_trees = 0;
}

const std::string& BehaviorTreeFactory::mainTreeID() const {
  return impl_->main_tree;
}

Tree BehaviorTreeFactory::createTree(const std::string& id, Blackboard::Ptr blackboard) {
  return impl_->instantiate(id, std::move(blackboard));
}

Tree BehaviorTreeFactory::createTreeFromText(const std::string& xml, Blackboard::Ptr blackboard) {
  if (!impl_->trees.empty()) clearRegisteredBehaviorTrees();
  registerBehaviorTreeFromText(xml);
  return createTree("", std::move(blackboard));
}

Tree BehaviorTreeFactory::createTreeFromFile(const std::filesystem::path& path,
                                             Blackboard::Ptr blackboard) {
  if (!impl_->trees.empty()) clearRegisteredBehaviorTrees();
  registerBehaviorTreeFromFile(path);
  return createTree("", std::move(blackboard));
}

const std::map<std::string, TreeNodeManifest>& BehaviorTreeFactory::manifests() const {
  return impl_->every_manifest();
}
const std::set<std::string>& BehaviorTreeFactory::builtinNodes() const {
  return impl_->builtin_ids();
}
const std::map<std::string, TreeNodeManifest>& BehaviorTreeFactory::subtreeModels() const {
  return impl_->subtree_models;
}

// ---------------- Tree ----------------

const std::map<std::string, TreeNodeManifest>& Tree::manifests() const {
  if (!builtin_manifests_) return manifests_;
  std::lock_guard<std::mutex> lock(*all_manifests_mutex_);
  if (!all_manifests_) {
    auto all = std::make_shared<std::map<std::string, TreeNodeManifest>>(*builtin_manifests_);
    for (const auto& [id, m] : manifests_) all->insert_or_assign(id, m);
    all_manifests_ = std::move(all);
  }
  return *all_manifests_;
}

Tree::~Tree() {
  if (!subtrees_.empty()) {
    try {
      haltTree();
    } catch (...) {
    }
  }
}

TreeNode* Tree::rootNode() const {
  if (subtrees_.empty() || subtrees_.front()->nodes.empty()) return nullptr;
  return subtrees_.front()->nodes.front();
}

Blackboard::Ptr Tree::rootBlackboard() const {
  return subtrees_.empty() ? nullptr : subtrees_.front()->blackboard;
}

std::vector<TreeNode*> Tree::nodes() const {
  std::vector<TreeNode*> out;
  for (const auto& n : owned_) out.push_back(n.get());
  return out;
}

TreeNode* Tree::nodeByUID(uint16_t uid) const {
  for (const auto& n : owned_)
    if (n->UID() == uid) return n.get();
  return nullptr;
}

static NodeStatus tickRoot(Tree& tree, TreeContext& ctx, bool exactly_once) {
  TreeNode* root = tree.rootNode();
  if (!root) throw RuntimeError("empty tree");
  ctx.wake_up = false;
  NodeStatus s = root->executeTick();
  while (!exactly_once && s == NodeStatus::RUNNING && ctx.wake_up) {
    ctx.wake_up = false;
    s = root->executeTick();
  }
  if (isStatusCompleted(s)) root->resetStatus();
  return s;
}

NodeStatus Tree::tickOnce() {
  return tickRoot(*this, *context_, false);
}
NodeStatus Tree::tickExactlyOnce() {
  return tickRoot(*this, *context_, true);
}

NodeStatus Tree::tickWhileRunning(std::chrono::milliseconds period) {
  NodeStatus s = tickOnce();
  while (s == NodeStatus::RUNNING) {
    sleep(period);
    s = tickOnce();
  }
  return s;
}

void Tree::sleep(std::chrono::steady_clock::duration timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (!context_->wake_up && std::chrono::steady_clock::now() < end)
    std::this_thread::sleep_for(std::chrono::microseconds(200));
}

void Tree::haltTree() {
  if (TreeNode* root = rootNode()) {
    if (root->status() == NodeStatus::RUNNING) root->haltNode();
    root->resetStatus();
  }
}

int Tree::addObserver(TreeContext::StatusCallback callback) {
  std::scoped_lock lock(context_->observers_mutex);
  const int id = context_->next_observer_id++;
  context_->observers.emplace_back(id, std::move(callback));
  context_->has_observers = true;
  return id;
}

void Tree::removeObserver(int id) {
  std::scoped_lock lock(context_->observers_mutex);  // waits for a call in flight
  auto& obs = context_->observers;
  obs.erase(std::remove_if(obs.begin(), obs.end(), [id](const auto& p) { return p.first == id; }),
            obs.end());
  context_->has_observers = !obs.empty();
}

}  // namespace airet::bt
