// airet.KnowledgeBase: loading, names, typed access, updates, the journal and the checks of the
// knowledge room, with names (local, prefixed or full IRIs) instead of term ids.
#include <filesystem>
#include <string>
#include <vector>

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "airet/knowledge/knowledge.hpp"
#include "bindings.hpp"
#include "handles.hpp"

namespace py = pybind11;
namespace kn = airet::knowledge;

namespace airet::python {
namespace {

constexpr const char* kOwl = "http://www.w3.org/2002/07/owl#";
constexpr const char* kXsd = "http://www.w3.org/2001/XMLSchema#";

// An explicit literal for the update API: Literal("0.2", "xsd:double").
struct Literal {
  std::string lexical;
  std::string datatype;
};
// An explicit resource, when a plain string would be read as text.
struct Resource {
  std::string name;
};

std::vector<std::filesystem::path> to_paths(const py::object& paths) {
  std::vector<std::filesystem::path> out;
  if (paths.is_none()) return out;
  if (py::isinstance<py::str>(paths) || py::hasattr(paths, "__fspath__"))
    return {py::cast<std::filesystem::path>(paths)};
  for (py::handle p : paths) out.push_back(py::cast<std::filesystem::path>(p));
  return out;
}

std::string expand(const kn::KnowledgeBase& kb, const std::string& name) {
  const auto colon = name.find(':');
  if (colon == std::string::npos || name.find("://") != std::string::npos) return name;
  if (auto ns = kb.prefix_iri(name.substr(0, colon))) return *ns + name.substr(colon + 1);
  return name;
}

// A term as a Python value: resources by local name, literals by their value.
py::object to_python(const kn::KnowledgeBase& kb, kn::TermId id) {
  const kn::Term& t = kb.term(id);
  if (t.kind != kn::TermKind::Literal) return py::str(std::string(kb.local_name(id)));
  const std::string dt = t.datatype ? kb.term(t.datatype).text : std::string();
  if (dt == std::string(kXsd) + "boolean") return py::bool_(t.text == "true" || t.text == "1");
  if (t.has_number) {
    static const char* kIntegers[] = {"integer",
                                      "int",
                                      "long",
                                      "short",
                                      "byte",
                                      "nonNegativeInteger",
                                      "positiveInteger",
                                      "unsignedInt",
                                      "unsignedLong",
                                      "nonPositiveInteger",
                                      "negativeInteger"};
    for (const char* suffix : kIntegers)
      if (dt == std::string(kXsd) + suffix) return py::int_(static_cast<long long>(t.number));
    return py::float_(t.number);
  }
  return py::str(t.text);
}

// A Python value for an update. Strings are resources for object properties (and names that
// resolve), text for datatype properties; Literal and Resource say it explicitly.
kn::Value to_value(kn::KnowledgeBase& kb, kn::TermId property, const py::handle& v) {
  if (py::isinstance<Literal>(v)) {
    const auto& l = v.cast<const Literal&>();
    return kn::Value::literal(l.lexical, expand(kb, l.datatype));
  }
  if (py::isinstance<Resource>(v)) return kn::Value::resource(kb.require(v.cast<Resource>().name));
  if (py::isinstance<py::bool_>(v)) return kn::Value::boolean(v.cast<bool>());
  if (py::isinstance<py::int_>(v)) return kn::Value::integer(v.cast<std::int64_t>());
  if (py::isinstance<py::float_>(v)) return kn::Value::number(v.cast<double>());
  if (!py::isinstance<py::str>(v))
    throw py::type_error("value must be bool, int, float, str, airet.Literal or airet.Resource");
  const std::string text = v.cast<std::string>();
  const kn::TermId datatype_property = kb.find_iri(std::string(kOwl) + "DatatypeProperty");
  const kn::TermId object_property = kb.find_iri(std::string(kOwl) + "ObjectProperty");
  if (datatype_property && kb.is_instance_of(property, datatype_property))
    return kn::Value::text(text);
  if (object_property && kb.is_instance_of(property, object_property))
    return kn::Value::resource(kb.require(text));
  if (kn::TermId id = kb.resolve(text)) return kn::Value::resource(id);
  return kn::Value::text(text);
}

py::list names(const kn::KnowledgeBase& kb, std::span<const kn::TermId> ids) {
  py::list out;
  for (kn::TermId id : ids) out.append(to_python(kb, id));
  return out;
}

py::dict stats_dict(const kn::Stats& s) {
  py::dict d;
  d["asserted_triples"] = s.asserted_triples;
  d["inferred_triples"] = s.inferred_triples;
  d["terms"] = s.terms;
  d["classes"] = s.classes;
  d["properties"] = s.properties;
  d["individuals"] = s.individuals;
  d["files"] = s.files;
  d["load_ms"] = s.load_ms;
  d["image_cache"] = s.image_cache;
  d["entailment_ms"] = s.entailment_ms;
  return d;
}

kn::Syntax parse_syntax(const std::string& s) {
  if (s == "turtle" || s == "ttl") return kn::Syntax::Turtle;
  if (s == "ntriples" || s == "nt") return kn::Syntax::NTriples;
  if (s == "rdfxml" || s == "xml" || s == "owl") return kn::Syntax::RdfXml;
  if (s == "guess") return kn::Syntax::Guess;
  throw py::value_error("syntax must be 'turtle', 'ntriples', 'rdfxml' or 'guess', not '" + s +
                        "'");
}

// Two names as ids, the first resolved first (so an error names the first unknown one).
std::pair<kn::TermId, kn::TermId> require2(const kn::KnowledgeBase& kb, const std::string& a,
                                           const std::string& b) {
  const kn::TermId first = kb.require(a);
  return {first, kb.require(b)};
}

using Handle = KnowledgeHandle;
using HandlePtr = KnowledgeHandlePtr;

// Typed getter: fn(kb, subject, property) -> optional<T>.
template <class Getter>
auto typed(Getter getter) {
  return [getter](Handle& h, const std::string& subject, const std::string& property) {
    return locked(h.mutex, [&] {
      const auto ids = require2(h.kb, subject, property);
      return (h.kb.*getter)(ids.first, ids.second);
    });
  };
}

}  // namespace

void bind_knowledge(py::module_& m) {
  m.def(
      "default_image_cache",
      [] {
        const auto dir = kn::default_image_cache();
        return dir.empty() ? py::object(py::none()) : py::cast(dir.string());
      },
      "The image cache the command line uses ($AIRET_CACHE_DIR, $XDG_CACHE_HOME/airet or "
      "~/.cache/airet), or None when AIRET_CACHE_DIR is 'off' or neither HOME nor "
      "XDG_CACHE_HOME is set.");
  py::class_<Literal>(m, "Literal", "An explicit literal for updates: Literal('0.2', 'xsd:double')")
      .def(py::init<std::string, std::string>(), py::arg("lexical"), py::arg("datatype"))
      .def_readonly("lexical", &Literal::lexical)
      .def_readonly("datatype", &Literal::datatype);
  py::class_<Resource>(m, "Resource", "An explicit resource for updates: Resource('airet:Failed')")
      .def(py::init<std::string>(), py::arg("name"))
      .def_readonly("name", &Resource::name);

  py::class_<kn::Diagnostic>(m, "Diagnostic")
      .def_property_readonly("severity",
                             [](const kn::Diagnostic& d) { return kn::to_string(d.severity); })
      .def_readonly("file", &kn::Diagnostic::file)
      .def_readonly("line", &kn::Diagnostic::line)
      .def_readonly("check", &kn::Diagnostic::check)
      .def_readonly("message", &kn::Diagnostic::message)
      .def("__str__", &kn::Diagnostic::to_string)
      .def("__repr__",
           [](const kn::Diagnostic& d) { return "<airet.Diagnostic " + d.to_string() + ">"; });

  py::class_<Handle, HandlePtr>(m, "KnowledgeBase",
                                "The knowledge base: OWL files (Turtle, N-Triples, RDF/XML) with "
                                "entailment, typed access, updates and a journal.")
      .def(py::init([](const py::object& paths, const py::object& journal, bool follow_imports,
                       const py::object& image_cache) {
             kn::LoadOptions options;
             options.follow_imports = follow_imports;
             if (!journal.is_none()) options.journal = py::cast<std::filesystem::path>(journal);
             if (!image_cache.is_none())
               options.image_cache = py::cast<std::filesystem::path>(image_cache);
             auto files = to_paths(paths);
             auto h = std::make_shared<Handle>();
             without_gil(h->mutex, [&] { h->kb = kn::KnowledgeBase::load(files, options); });
             return h;
           }),
           py::arg("paths") = py::none(), py::kw_only(), py::arg("journal") = py::none(),
           py::arg("follow_imports") = true, py::arg("image_cache") = py::none(),
           "Loads files or folders (a str/path or a list of them); journal: replay and append "
           "updates to this file; image_cache: a folder of store images (e.g. "
           "airet.default_image_cache()), so that a second load of the same files reads the "
           "image instead of parsing.")
      .def(
          "load",
          [](Handle& h, const py::object& paths) {
            auto files = to_paths(paths);
            without_gil(h.mutex, [&] { h.kb.load_paths(files); });
          },
          py::arg("paths"), "Loads more files; call Reasoner.invalidate() afterwards.")
      .def(
          "load_text",
          [](Handle& h, const std::string& text, const std::string& syntax,
             const std::string& name) {
            const kn::Syntax s = parse_syntax(syntax);
            without_gil(h.mutex, [&] { h.kb.load_text(text, s, name); });
          },
          py::arg("text"), py::arg("syntax") = "turtle", py::arg("name") = "<text>")
      .def("stats",
           [](Handle& h) { return stats_dict(locked(h.mutex, [&] { return h.kb.stats(); })); })
      .def_property_readonly(
          "diagnostics",
          [](Handle& h) { return locked(h.mutex, [&] { return h.kb.diagnostics(); }); })
      .def_property_readonly(
          "loaded_files",
          [](Handle& h) { return locked(h.mutex, [&] { return h.kb.loaded_files(); }); })
      // names
      .def(
          "resolve",
          [](Handle& h, const std::string& name) -> py::object {
            return locked(h.mutex, [&]() -> py::object {
              const kn::TermId id = h.kb.resolve(name);
              if (!id) return py::none();
              return py::str(h.kb.term(id).text);
            });
          },
          py::arg("name"), "Full IRI of a name, or None.")
      .def(
          "closest_names",
          [](Handle& h, const std::string& name, std::size_t n) {
            return locked(h.mutex, [&] { return h.kb.closest_names(name, n); });
          },
          py::arg("name"), py::arg("max_results") = 3)
      .def(
          "__contains__",
          [](Handle& h, const std::string& name) {
            return locked(h.mutex, [&] { return h.kb.resolve(name) != kn::kNoTerm; });
          },
          py::arg("name"))
      // queries
      .def(
          "objects",
          [](Handle& h, const std::string& s, const std::string& p) {
            return locked(h.mutex, [&] {
              return names(h.kb, [&] {
                const auto ids = require2(h.kb, s, p);
                return h.kb.objects(ids.first, ids.second);
              }());
            });
          },
          py::arg("subject"), py::arg("property"),
          "Values of (subject, property), entailment included: local names or literal values.")
      .def(
          "subjects",
          [](Handle& h, const std::string& p, const std::string& o) {
            return locked(h.mutex, [&] {
              return names(h.kb, [&] {
                const auto ids = require2(h.kb, p, o);
                return h.kb.subjects(ids.first, ids.second);
              }());
            });
          },
          py::arg("property"), py::arg("object"))
      .def(
          "value",
          [](Handle& h, const std::string& s, const std::string& p) -> py::object {
            return locked(h.mutex, [&]() -> py::object {
              const kn::TermId o = [&] {
                const auto ids = require2(h.kb, s, p);
                return h.kb.object(ids.first, ids.second);
              }();
              return o ? to_python(h.kb, o) : py::none();
            });
          },
          py::arg("subject"), py::arg("property"), "The first value, or None.")
      .def(
          "facts",
          [](Handle& h, const std::string& s) {
            return locked(h.mutex, [&] {
              py::list out;
              for (const kn::Fact& f : h.kb.facts_about(h.kb.require(s)))
                out.append(
                    py::make_tuple(h.kb.display(f.triple.predicate), h.kb.display(f.triple.object),
                                   f.origin == kn::Origin::Asserted ? "asserted" : "inferred"));
              return out;
            });
          },
          py::arg("subject"), "(predicate, object, 'asserted'|'inferred') for every fact.")
      .def(
          "types",
          [](Handle& h, const std::string& s) {
            return locked(h.mutex, [&] { return names(h.kb, h.kb.types(h.kb.require(s))); });
          },
          py::arg("individual"))
      .def(
          "most_specific_types",
          [](Handle& h, const std::string& s) {
            return locked(h.mutex, [&] {
              const auto ids = h.kb.most_specific_types(h.kb.require(s));
              return names(h.kb, ids);
            });
          },
          py::arg("individual"))
      .def(
          "instances_of",
          [](Handle& h, const std::string& c) {
            return locked(h.mutex, [&] { return names(h.kb, h.kb.instances_of(h.kb.require(c))); });
          },
          py::arg("cls"))
      .def(
          "is_instance_of",
          [](Handle& h, const std::string& i, const std::string& c) {
            return locked(h.mutex, [&] {
              const auto ids = require2(h.kb, i, c);
              return h.kb.is_instance_of(ids.first, ids.second);
            });
          },
          py::arg("individual"), py::arg("cls"))
      // typed access
      .def("number", typed(&kn::KnowledgeBase::number), py::arg("subject"), py::arg("property"),
           "A numeric data property (SI units: metres, kilograms), or None.")
      .def("integer", typed(&kn::KnowledgeBase::integer), py::arg("subject"), py::arg("property"))
      .def("boolean", typed(&kn::KnowledgeBase::boolean), py::arg("subject"), py::arg("property"))
      .def("text", typed(&kn::KnowledgeBase::text), py::arg("subject"), py::arg("property"))
      .def("probability", typed(&kn::KnowledgeBase::probability), py::arg("subject"),
           py::arg("property"), "A number in [0, 1], or None.")
      // updates (journalled and fsync'd when a journal is open: the GIL is released)
      .def(
          "set",
          [](Handle& h, const std::string& s, const std::string& p, const py::handle& v) {
            kn::TermId subject, property;
            kn::Value value = locked(h.mutex, [&] {
              subject = h.kb.require(s);
              property = h.kb.require(p);
              return to_value(h.kb, property, v);
            });
            without_gil(h.mutex, [&] { h.kb.set(subject, property, value); });
          },
          py::arg("subject"), py::arg("property"), py::arg("value"),
          "Replaces every asserted value of (subject, property).")
      .def(
          "add",
          [](Handle& h, const std::string& s, const std::string& p, const py::handle& v) {
            kn::TermId subject, property;
            kn::Value value = locked(h.mutex, [&] {
              subject = h.kb.require(s);
              property = h.kb.require(p);
              return to_value(h.kb, property, v);
            });
            without_gil(h.mutex, [&] { h.kb.add(subject, property, value); });
          },
          py::arg("subject"), py::arg("property"), py::arg("value"))
      .def(
          "remove",
          [](Handle& h, const std::string& s, const std::string& p, const py::handle& v) {
            kn::TermId subject, property;
            kn::Value value = locked(h.mutex, [&] {
              subject = h.kb.require(s);
              property = h.kb.require(p);
              return to_value(h.kb, property, v);
            });
            return without_gil(h.mutex, [&] { return h.kb.remove(subject, property, value); });
          },
          py::arg("subject"), py::arg("property"), py::arg("value"),
          "False when the triple was not asserted.")
      .def(
          "clear",
          [](Handle& h, const std::string& s, const std::string& p) {
            return without_gil(h.mutex, [&] {
              const auto ids = require2(h.kb, s, p);
              return h.kb.clear(ids.first, ids.second);
            });
          },
          py::arg("subject"), py::arg("property"))
      .def_property_readonly(
          "version", [](Handle& h) { return locked(h.mutex, [&] { return h.kb.version(); }); })
      .def(
          "version_of",
          [](Handle& h, const std::string& s) {
            return locked(h.mutex, [&] { return h.kb.version_of(h.kb.require(s)); });
          },
          py::arg("subject"))
      // persistence and checks
      .def(
          "open_journal",
          [](Handle& h, const std::filesystem::path& path) {
            without_gil(h.mutex, [&] { h.kb.open_journal(path); });
          },
          py::arg("path"), "Replays the journal (creating it) and appends every later update.")
      .def_property_readonly(
          "journal", [](Handle& h) { return locked(h.mutex, [&] { return h.kb.journal_path(); }); })
      .def(
          "save_turtle",
          [](Handle& h, const std::filesystem::path& path) {
            without_gil(h.mutex, [&] { h.kb.save_turtle(path); });
          },
          py::arg("path"), "Writes the asserted graph atomically.")
      .def(
          "validate",
          [](Handle& h) { return without_gil(h.mutex, [&] { return h.kb.validate(); }); },
          "Our own checks (no DL reasoner), sorted by file and line.");
}

}  // namespace airet::python
