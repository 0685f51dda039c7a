// Loading Turtle / N-Triples (serd) and RDF/XML (raptor2), folders, and owl:imports through local
// catalogs. Both parsers have traps (docs/knowledge.md): serd crashes on very deep nesting and
// reports an undefined prefix without a line, raptor resolves XML external entities by default and
// loses line numbers on XML errors. So: nesting depth and NUL bytes are checked before parsing,
// positions are tracked here, and raptor runs with entity loading, network and file access off.
#include <raptor2/raptor2.h>
#include <serd/serd.h>
#include <tinyxml2.h>

#include <algorithm>
#include <chrono>
#include <cstdarg>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <sstream>

#include "airet/knowledge/vocabulary.hpp"
#include "impl.hpp"

namespace airet::knowledge {

namespace fs = std::filesystem;
using detail::CompactLocation;
using detail::Impl;

namespace {

struct ImportRequest {
  std::string iri;
  unsigned line;
};

// State of one file being parsed.
struct FileParse {
  Impl& impl;
  std::uint32_t file_number;  // 1-based index into impl.files
  std::string name;
  std::string_view text;
  std::string blank_prefix;
  std::size_t pos = 0;
  unsigned line = 1;
  unsigned statement_line = 1;  // line of the last non-blank byte the parser read
  std::vector<Diagnostic> errors;
  std::vector<ImportRequest> imports;
  std::vector<std::string> ontology_iris;
  SerdEnv* env = nullptr;
  raptor_parser* raptor = nullptr;
  unsigned fed_line = 1;  // raptor: line of the chunk being parsed

  void error(unsigned at_line, std::string message, Severity severity = Severity::Error) {
    if (severity == Severity::Error &&
        std::count_if(errors.begin(), errors.end(),
                      [](const Diagnostic& d) { return d.severity == Severity::Error; }) >= 5)
      return;  // parsers report follow-on errors; the first few are the useful ones
    errors.push_back({severity, name, at_line, "syntax", std::move(message)});
  }

  void add(TermId s, TermId p, TermId o, unsigned at_line) {
    const Triple t{s, p, o};
    impl.assert_triple(t, CompactLocation{file_number, at_line});
    if (p == impl.wk.owl_imports && impl.term(o).kind == TermKind::Iri)
      imports.push_back({impl.term(o).text, at_line});
    if (p == impl.wk.rdf_type && o == impl.wk.owl_ontology && impl.term(s).kind == TermKind::Iri)
      ontology_iris.push_back(impl.term(s).text);
    const Term& obj = impl.term(o);
    if (obj.kind == TermKind::Literal && obj.datatype != kNoTerm) {
      double unused = 0;
      bool numeric = false;
      std::string bad =
          detail::check_lexical(obj.text, impl.term(obj.datatype).text, &unused, &numeric);
      if (!bad.empty())
        errors.push_back({Severity::Error, name, at_line, "datatype",
                          bad + " (triple " + impl.display(t) + ")"});
    }
  }
};

// ---- pre-checks -----------------------------------------------------------------------------

// Nesting depth of Turtle ([ ] and ( )) outside strings, IRIs and comments; NUL bytes.
bool precheck_turtle(FileParse& fp, std::size_t max_depth) {
  std::size_t depth = 0;
  unsigned line = 1;
  const std::string_view s = fp.text;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (c == '\n') {
      ++line;
    } else if (c == '\0') {
      fp.error(line, "NUL byte in the file");
      return false;
    } else if (c == '#') {
      while (i + 1 < s.size() && s[i + 1] != '\n') ++i;
    } else if (c == '<') {
      while (i + 1 < s.size() && s[i + 1] != '>' && s[i + 1] != '\n') ++i;
    } else if (c == '"' || c == '\'') {
      const bool long_string = i + 2 < s.size() && s[i + 1] == c && s[i + 2] == c;
      if (long_string) {
        i += 3;
        while (i < s.size() && !(s[i] == c && i + 2 < s.size() && s[i + 1] == c && s[i + 2] == c)) {
          if (s[i] == '\\') ++i;
          if (i < s.size() && s[i] == '\n') ++line;
          if (i < s.size() && s[i] == '\0') {
            fp.error(line, "NUL byte in the file");
            return false;
          }
          ++i;
        }
        i += 2;
      } else {
        ++i;
        while (i < s.size() && s[i] != c && s[i] != '\n') {
          if (s[i] == '\\') ++i;
          ++i;
        }
      }
    } else if (c == '[' || c == '(') {
      if (++depth > max_depth) {
        fp.error(line, "nesting deeper than " + std::to_string(max_depth) + " levels");
        return false;
      }
    } else if ((c == ']' || c == ')') && depth > 0) {
      --depth;
    }
  }
  return true;
}

// Element nesting depth of XML, skipping comments, processing instructions, CDATA and DOCTYPE.
bool precheck_xml(FileParse& fp, std::size_t max_depth) {
  std::size_t depth = 0;
  unsigned line = 1;
  const std::string_view s = fp.text;
  auto skip_to = [&](std::size_t& i, std::string_view end) {
    const auto at = s.find(end, i);
    const std::size_t stop = at == std::string_view::npos ? s.size() : at + end.size();
    line += static_cast<unsigned>(std::count(s.begin() + static_cast<std::ptrdiff_t>(i),
                                             s.begin() + static_cast<std::ptrdiff_t>(stop), '\n'));
    i = stop - 1;
  };
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (c == '\n') {
      ++line;
      continue;
    }
    if (c == '\0') {
      fp.error(line, "NUL byte in the file");
      return false;
    }
    if (c != '<' || i + 1 >= s.size()) continue;
    const std::string_view rest = s.substr(i);
    if (rest.rfind("<!--", 0) == 0) {
      skip_to(i, "-->");
    } else if (rest.rfind("<?", 0) == 0) {
      skip_to(i, "?>");
    } else if (rest.rfind("<![CDATA[", 0) == 0) {
      skip_to(i, "]]>");
    } else if (rest.rfind("<!", 0) == 0) {
      // DOCTYPE, possibly with an internal subset [ ... ]
      const auto bracket = s.find('[', i), close = s.find('>', i);
      if (bracket != std::string_view::npos && bracket < close)
        skip_to(i, "]>");
      else
        skip_to(i, ">");
    } else if (s[i + 1] == '/') {
      if (depth > 0) --depth;
      skip_to(i, ">");
    } else {
      // start tag: find its end, honouring quoted attribute values
      std::size_t j = i + 1;
      char quote = 0;
      for (; j < s.size(); ++j) {
        if (s[j] == '\n') ++line;
        if (quote) {
          if (s[j] == quote) quote = 0;
        } else if (s[j] == '"' || s[j] == '\'') {
          quote = s[j];
        } else if (s[j] == '>') {
          break;
        }
      }
      const bool self_closing = j < s.size() && s[j - 1] == '/';
      if (!self_closing && ++depth > max_depth) {
        fp.error(line, "XML nesting deeper than " + std::to_string(max_depth) + " levels");
        return false;
      }
      i = j;
    }
  }
  return true;
}

// ---- serd -----------------------------------------------------------------------------------

size_t serd_read(void* buf, size_t size, size_t nmemb, void* stream) {
  auto* fp = static_cast<FileParse*>(stream);
  const std::size_t want = size * nmemb;
  const std::size_t n = std::min(want, fp->text.size() - fp->pos);
  auto* out = static_cast<char*>(buf);
  for (std::size_t i = 0; i < n; ++i) {
    const char c = fp->text[fp->pos + i];
    out[i] = c;
    if (c == '\n')
      ++fp->line;
    else if (c != ' ' && c != '\t' && c != '\r')
      fp->statement_line = fp->line;
  }
  fp->pos += n;
  return n;
}

int serd_stream_error(void*) {
  return 0;
}

SerdStatus serd_on_error(void* handle, const SerdError* error) {
  auto* fp = static_cast<FileParse*>(handle);
  char buf[512];
  va_list args;
  va_copy(args, *error->args);
  std::vsnprintf(buf, sizeof buf, error->fmt, args);
  va_end(args);
  std::string message(buf);
  while (!message.empty() && (message.back() == '\n' || message.back() == ' ')) message.pop_back();
  fp->error(error->line > 0 ? error->line : fp->statement_line, message);
  return SERD_SUCCESS;
}

SerdStatus serd_on_base(void* handle, const SerdNode* uri) {
  auto* fp = static_cast<FileParse*>(handle);
  return serd_env_set_base_uri(fp->env, uri);
}

SerdStatus serd_on_prefix(void* handle, const SerdNode* name, const SerdNode* uri) {
  auto* fp = static_cast<FileParse*>(handle);
  const SerdStatus st = serd_env_set_prefix(fp->env, name, uri);
  if (st == SERD_SUCCESS) {
    SerdNode expanded = serd_env_expand_node(fp->env, uri);
    const std::string ns = expanded.buf ? reinterpret_cast<const char*>(expanded.buf)
                                        : reinterpret_cast<const char*>(uri->buf);
    serd_node_free(&expanded);
    const std::string prefix(reinterpret_cast<const char*>(name->buf), name->n_bytes);
    if (!prefix.empty()) fp->impl.prefixes.try_emplace(prefix, ns);
  }
  return st;
}

// Expands a URI or CURIE node; kNoTerm (and an error) when the prefix is undefined.
TermId serd_resource(FileParse& fp, const SerdNode* node) {
  if (node->type == SERD_BLANK)
    return fp.impl.intern_blank(
        fp.blank_prefix + std::string(reinterpret_cast<const char*>(node->buf), node->n_bytes));
  // Hot path of every triple: build the full IRI in a reused buffer, allocating nothing.
  thread_local std::string scratch;
  const std::string_view written(reinterpret_cast<const char*>(node->buf), node->n_bytes);
  if (node->type == SERD_URI && serd_uri_string_has_scheme(node->buf))
    return fp.impl.intern_iri(written);  // absolute: nothing to resolve
  SerdChunk head{nullptr, 0}, tail{nullptr, 0};
  if (node->type == SERD_CURIE && serd_env_expand(fp.env, node, &head, &tail) == SERD_SUCCESS) {
    scratch.assign(reinterpret_cast<const char*>(head.buf), head.len)
        .append(reinterpret_cast<const char*>(tail.buf), tail.len);
    return fp.impl.intern_iri(scratch);
  }
  SerdNode expanded = serd_env_expand_node(fp.env, node);
  if (!expanded.buf) {
    const std::string text(reinterpret_cast<const char*>(node->buf), node->n_bytes);
    if (node->type == SERD_CURIE)
      fp.error(fp.statement_line,
               "undefined prefix '" + text.substr(0, text.find(':')) + ":' in " + text);
    else
      fp.error(fp.statement_line, "cannot resolve IRI <" + text + ">");
    return kNoTerm;
  }
  const TermId id = fp.impl.intern_iri(
      std::string_view(reinterpret_cast<const char*>(expanded.buf), expanded.n_bytes));
  serd_node_free(&expanded);
  return id;
}

SerdStatus serd_on_statement(void* handle, SerdStatementFlags, const SerdNode*,
                             const SerdNode* subject, const SerdNode* predicate,
                             const SerdNode* object, const SerdNode* datatype,
                             const SerdNode* language) {
  auto* fp = static_cast<FileParse*>(handle);
  const TermId s = serd_resource(*fp, subject);
  const TermId p = serd_resource(*fp, predicate);
  TermId o = kNoTerm;
  if (object->type == SERD_LITERAL) {
    TermId dt = kNoTerm;
    if (datatype && datatype->buf) {
      dt = serd_resource(*fp, datatype);
      if (dt == kNoTerm) return SERD_ERR_BAD_CURIE;
    }
    const std::string_view lang =
        language && language->buf
            ? std::string_view(reinterpret_cast<const char*>(language->buf), language->n_bytes)
            : std::string_view();
    o = fp->impl.intern_literal(
        std::string_view(reinterpret_cast<const char*>(object->buf), object->n_bytes), dt, lang);
  } else {
    o = serd_resource(*fp, object);
  }
  if (s == kNoTerm || p == kNoTerm || o == kNoTerm) return SERD_ERR_BAD_CURIE;
  fp->add(s, p, o, fp->statement_line);
  return SERD_SUCCESS;
}

void parse_serd(FileParse& fp, Syntax syntax, const std::string& base_uri) {
  SerdNode base =
      serd_node_from_string(SERD_URI, reinterpret_cast<const uint8_t*>(base_uri.c_str()));
  fp.env = serd_env_new(&base);
  SerdReader* reader =
      serd_reader_new(syntax == Syntax::NTriples ? SERD_NTRIPLES : SERD_TURTLE, &fp, nullptr,
                      serd_on_base, serd_on_prefix, serd_on_statement, nullptr);
  serd_reader_set_strict(reader, true);
  serd_reader_set_error_sink(reader, serd_on_error, &fp);
  // Page size 1: serd pulls one byte at a time, so the statement callback knows its line.
  const SerdStatus st =
      serd_reader_read_source(reader, serd_read, serd_stream_error, &fp,
                              reinterpret_cast<const uint8_t*>(fp.name.c_str()), 1);
  if (st != SERD_SUCCESS && st != SERD_FAILURE &&
      std::none_of(fp.errors.begin(), fp.errors.end(),
                   [](const Diagnostic& d) { return d.severity == Severity::Error; }))
    fp.error(fp.statement_line, reinterpret_cast<const char*>(serd_strerror(st)));
  serd_reader_free(reader);
  serd_env_free(fp.env);
  fp.env = nullptr;
}

// ---- raptor ---------------------------------------------------------------------------------

// One raptor world for the process, created once and never freed: freeing worlds races inside
// libxml2 (dependencies.md §3). Parsing is serialised by a mutex for the same reason.
std::mutex raptor_mutex;
raptor_world* raptor_world_instance() {
  static raptor_world* world = [] {
    raptor_world* w = raptor_new_world();
    raptor_world_open(w);
    return w;
  }();
  return world;
}

unsigned raptor_line(FileParse& fp) {
  if (fp.raptor) {
    const int l = raptor_locator_line(raptor_parser_get_locator(fp.raptor));
    if (l > 0) return static_cast<unsigned>(l);
  }
  return fp.fed_line;
}

void raptor_on_log(void* user_data, raptor_log_message* message) {
  auto* fp = static_cast<FileParse*>(user_data);
  if (!fp) return;
  unsigned at = fp->fed_line;
  if (message->locator && message->locator->line > 0)
    at = static_cast<unsigned>(message->locator->line);
  std::string text = message->text ? message->text : "RDF/XML error";
  if (message->level >= RAPTOR_LOG_LEVEL_ERROR)
    fp->error(at, text);
  else if (message->level == RAPTOR_LOG_LEVEL_WARN)
    fp->error(at, text, Severity::Warning);
}

TermId raptor_resource(FileParse& fp, raptor_term* term) {
  switch (term->type) {
    case RAPTOR_TERM_TYPE_URI:
      return fp.impl.intern_iri(
          reinterpret_cast<const char*>(raptor_uri_as_string(term->value.uri)));
    case RAPTOR_TERM_TYPE_BLANK:
      return fp.impl.intern_blank(
          fp.blank_prefix + std::string(reinterpret_cast<const char*>(term->value.blank.string),
                                        term->value.blank.string_len));
    case RAPTOR_TERM_TYPE_LITERAL: {
      TermId dt = kNoTerm;
      if (term->value.literal.datatype)
        dt = fp.impl.intern_iri(
            reinterpret_cast<const char*>(raptor_uri_as_string(term->value.literal.datatype)));
      const std::string_view lang =
          term->value.literal.language
              ? std::string_view(reinterpret_cast<const char*>(term->value.literal.language),
                                 term->value.literal.language_len)
              : std::string_view();
      return fp.impl.intern_literal(
          std::string_view(reinterpret_cast<const char*>(term->value.literal.string),
                           term->value.literal.string_len),
          dt, lang);
    }
    case RAPTOR_TERM_TYPE_UNKNOWN:
      break;
  }
  return kNoTerm;
}

void raptor_on_statement(void* user_data, raptor_statement* st) {
  auto* fp = static_cast<FileParse*>(user_data);
  const TermId s = raptor_resource(*fp, st->subject);
  const TermId p = raptor_resource(*fp, st->predicate);
  const TermId o = raptor_resource(*fp, st->object);
  if (s == kNoTerm || p == kNoTerm || o == kNoTerm) return;
  fp->add(s, p, o, raptor_line(*fp));
}

void raptor_on_namespace(void* user_data, raptor_namespace* ns) {
  auto* fp = static_cast<FileParse*>(user_data);
  const unsigned char* prefix = raptor_namespace_get_prefix(ns);
  raptor_uri* uri = raptor_namespace_get_uri(ns);
  if (prefix && uri)
    fp->impl.prefixes.try_emplace(reinterpret_cast<const char*>(prefix),
                                  reinterpret_cast<const char*>(raptor_uri_as_string(uri)));
}

void parse_rdfxml(FileParse& fp, const std::string& base_uri) {
  std::lock_guard lock(raptor_mutex);
  raptor_world* world = raptor_world_instance();
  raptor_world_set_log_handler(world, &fp, raptor_on_log);
  raptor_parser* parser = raptor_new_parser(world, "rdfxml");
  fp.raptor = parser;
  // Never fetch anything: no external entities, no network, no file access from inside a file.
  raptor_parser_set_option(parser, RAPTOR_OPTION_LOAD_EXTERNAL_ENTITIES, nullptr, 0);
  raptor_parser_set_option(parser, RAPTOR_OPTION_NO_NET, nullptr, 1);
  raptor_parser_set_option(parser, RAPTOR_OPTION_NO_FILE, nullptr, 1);
  raptor_parser_set_statement_handler(parser, &fp, raptor_on_statement);
  raptor_parser_set_namespace_handler(parser, &fp, raptor_on_namespace);
  raptor_uri* base =
      raptor_new_uri(world, reinterpret_cast<const unsigned char*>(base_uri.c_str()));
  if (raptor_parser_parse_start(parser, base) == 0) {
    // Fed one line at a time so that errors without a locator still get a line.
    std::size_t start = 0;
    const std::string_view text = fp.text;
    while (start < text.size()) {
      std::size_t end = text.find('\n', start);
      end = end == std::string_view::npos ? text.size() : end + 1;
      if (raptor_parser_parse_chunk(parser,
                                    reinterpret_cast<const unsigned char*>(text.data() + start),
                                    end - start, 0) != 0)
        break;
      if (end > start && text[end - 1] == '\n') ++fp.fed_line;
      start = end;
    }
    raptor_parser_parse_chunk(parser, nullptr, 0, 1);
  } else {
    fp.error(1, "cannot start the RDF/XML parser");
  }
  raptor_free_uri(base);
  raptor_free_parser(parser);
  fp.raptor = nullptr;
  raptor_world_set_log_handler(world, nullptr, nullptr);
}

// ---- files, folders, catalogs ---------------------------------------------------------------

Syntax syntax_of(const fs::path& path, std::string_view text) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  if (ext == ".ttl" || ext == ".turtle" || ext == ".n3") return Syntax::Turtle;
  if (ext == ".nt") return Syntax::NTriples;
  const auto first = text.find_first_not_of(" \t\r\n\xEF\xBB\xBF");
  if (first != std::string_view::npos && text[first] == '<' &&
      (text.substr(first, 5) == "<?xml" || text.find("<rdf:RDF") != std::string_view::npos ||
       text.substr(first, 2) == "<!" || text.find("<Ontology") != std::string_view::npos))
    return Syntax::RdfXml;
  return Syntax::Turtle;
}

bool is_loadable(const fs::path& path) {
  const std::string name = path.filename().string();
  if (name.empty() || name[0] == '.' || name == "catalog-v001.xml") return false;
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return ext == ".ttl" || ext == ".nt" || ext == ".owl" || ext == ".rdf" || ext == ".xml" ||
         ext == ".turtle" || ext == ".n3";
}

std::string file_uri(const fs::path& path) {
  SerdNode node = serd_node_new_file_uri(reinterpret_cast<const uint8_t*>(path.c_str()), nullptr,
                                         nullptr, true);
  std::string uri(reinterpret_cast<const char*>(node.buf), node.n_bytes);
  serd_node_free(&node);
  return uri;
}

std::string trim_iri(std::string iri) {
  while (!iri.empty() && (iri.back() == '#' || iri.back() == '/')) iri.pop_back();
  return iri;
}

struct Catalog {
  std::unordered_map<std::string, fs::path> entries;  // import IRI (trimmed) -> file
  std::unordered_set<std::string> read;               // catalog files already read
};

void read_catalog(Catalog& catalog, const fs::path& path, std::vector<Diagnostic>& diagnostics) {
  std::error_code ec;
  const fs::path canonical = fs::weakly_canonical(path, ec);
  if (!catalog.read.insert(canonical.string()).second) return;
  if (!fs::exists(path)) return;
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(path.c_str()) != tinyxml2::XML_SUCCESS) {
    diagnostics.push_back({Severity::Error, path.string(),
                           static_cast<unsigned>(doc.ErrorLineNum()), "syntax",
                           std::string("malformed catalog: ") + doc.ErrorStr()});
    return;
  }
  std::vector<const tinyxml2::XMLElement*> stack;
  if (doc.RootElement()) stack.push_back(doc.RootElement());
  while (!stack.empty()) {
    const auto* el = stack.back();
    stack.pop_back();
    for (const auto* child = el->FirstChildElement(); child; child = child->NextSiblingElement())
      stack.push_back(child);
    if (std::string_view(el->Name()) != "uri") continue;
    const char* name = el->Attribute("name");
    const char* uri = el->Attribute("uri");
    if (!name || !uri) continue;
    std::string target = uri;
    if (target.rfind("file://", 0) == 0)
      target = target.substr(7);
    else if (target.rfind("file:", 0) == 0)
      target = target.substr(5);
    if (target.find("://") != std::string::npos) continue;  // never the network
    fs::path file = fs::path(target).is_absolute() ? fs::path(target) : path.parent_path() / target;
    catalog.entries.try_emplace(trim_iri(name), file);
  }
}

std::optional<fs::path> resolve_import(const Catalog& catalog, const std::string& iri,
                                       const fs::path& from) {
  if (auto it = catalog.entries.find(trim_iri(iri)); it != catalog.entries.end()) return it->second;
  if (iri.rfind("file://", 0) == 0) return fs::path(iri.substr(7));
  const std::string trimmed = trim_iri(iri);
  const std::string segment = trimmed.substr(trimmed.find_last_of('/') + 1);
  if (segment.empty()) return std::nullopt;
  const fs::path dir = from.parent_path();
  for (const char* ext : {"", ".ttl", ".owl", ".rdf", ".nt"}) {
    const fs::path candidate = dir / (segment + ext);
    std::error_code ec;
    if (fs::is_regular_file(candidate, ec)) return candidate;
  }
  return std::nullopt;
}

}  // namespace

// Parses one text into the graph; returns the imports it asks for.
static std::vector<ImportRequest> parse_text(Impl& impl, std::string_view text, Syntax syntax,
                                             const std::string& name, const std::string& base_uri,
                                             const LoadOptions& options,
                                             std::vector<std::string>* ontology_iris) {
  impl.files.emplace_back(name);
  impl.reserve(text.size() / 40);  // ~40 bytes per triple in Turtle
  FileParse fp{impl,
               static_cast<std::uint32_t>(impl.files.size()),
               name,
               text,
               "f" + std::to_string(impl.files.size()) + "_",
               0,
               1,
               1,
               {},
               {},
               {},
               nullptr,
               nullptr,
               1};
  if (syntax == Syntax::Guess) syntax = syntax_of(name, text);
  if (syntax == Syntax::RdfXml) {
    const auto first = text.find("<Ontology");
    if (first != std::string_view::npos && text.find("<rdf:RDF") == std::string_view::npos) {
      fp.error(static_cast<unsigned>(std::count(
                   text.begin(), text.begin() + static_cast<std::ptrdiff_t>(first), '\n')) +
                   1,
               "OWL/XML is not supported; save the ontology as RDF/XML or Turtle");
    } else if (precheck_xml(fp, options.max_nesting_depth)) {
      parse_rdfxml(fp, base_uri);
    }
  } else if (precheck_turtle(fp, options.max_nesting_depth)) {
    parse_serd(fp, syntax, base_uri);
  }
  for (auto& d : fp.errors) impl.diagnostics.push_back(std::move(d));
  if (ontology_iris)
    for (auto& o : fp.ontology_iris) ontology_iris->push_back(trim_iri(o));
  return std::move(fp.imports);
}

static void throw_first_error(const Impl& impl, std::size_t from) {
  for (std::size_t i = from; i < impl.diagnostics.size(); ++i) {
    const Diagnostic& d = impl.diagnostics[i];
    if (d.severity != Severity::Error || (d.check != "syntax" && d.check != "import")) continue;
    std::string msg = d.file;
    if (!msg.empty()) msg += (d.line ? ":" + std::to_string(d.line) : std::string()) + ": ";
    throw KnowledgeError(msg + d.message);
  }
}

void KnowledgeBase::load_text(std::string_view text, Syntax syntax, const std::string& name,
                              const LoadOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const std::size_t first_diag = impl_->diagnostics.size();
  (void)parse_text(*impl_, text, syntax, name, "file:///" + name, options, nullptr);
  (void)impl_->materialise_all(false);
  impl_->load_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  if (options.throw_on_error) throw_first_error(*impl_, first_diag);
}

void KnowledgeBase::load_paths(const std::vector<fs::path>& paths, const LoadOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  Impl& impl = *impl_;
  const std::size_t first_diag = impl.diagnostics.size();
  Catalog catalog;
  for (const auto& c : options.catalogs) {
    if (!fs::exists(c))
      impl.diagnostics.push_back(
          {Severity::Error, c.string(), 0, "import", "catalog file does not exist"});
    read_catalog(catalog, c, impl.diagnostics);
  }

  std::vector<fs::path> queue;
  for (const auto& p : paths) {
    std::error_code ec;
    if (fs::is_directory(p, ec)) {
      std::vector<fs::path> inside;
      for (const auto& entry : fs::directory_iterator(p, ec))
        if (entry.is_regular_file() && is_loadable(entry.path())) inside.push_back(entry.path());
      std::sort(inside.begin(), inside.end());
      if (inside.empty())
        impl.diagnostics.push_back({Severity::Warning, p.string(), 0, "syntax",
                                    "folder holds no .ttl, .nt, .owl, .rdf or .xml file"});
      queue.insert(queue.end(), inside.begin(), inside.end());
    } else if (fs::is_regular_file(p, ec)) {
      queue.push_back(p);
    } else {
      impl.diagnostics.push_back(
          {Severity::Error, p.string(), 0, "syntax", "no such file or folder"});
    }
  }

  std::unordered_set<std::string> loaded;
  std::vector<std::string> ontology_iris;
  struct PendingImport {
    std::string iri;
    fs::path from;
    unsigned line;
  };
  std::vector<PendingImport> pending;
  for (std::size_t qi = 0; qi < queue.size(); ++qi) {
    const fs::path file = queue[qi];
    std::error_code ec;
    const std::string key = fs::weakly_canonical(file, ec).string();
    if (!loaded.insert(key).second) continue;
    read_catalog(catalog, file.parent_path() / "catalog-v001.xml", impl.diagnostics);
    const auto size = fs::file_size(file, ec);
    if (ec) {
      impl.diagnostics.push_back({Severity::Error, file.string(), 0, "syntax", "cannot read file"});
      continue;
    }
    if (size > options.max_file_bytes) {
      impl.diagnostics.push_back(
          {Severity::Error, file.string(), 0, "syntax",
           "file larger than " + std::to_string(options.max_file_bytes) + " bytes"});
      continue;
    }
    std::ifstream in(file, std::ios::binary);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (!in.good() && !in.eof()) {
      impl.diagnostics.push_back({Severity::Error, file.string(), 0, "syntax", "cannot read file"});
      continue;
    }
    auto imports = parse_text(impl, text, Syntax::Guess, file.string(),
                              file_uri(fs::absolute(file)), options, &ontology_iris);
    if (!options.follow_imports) continue;
    for (auto& imp : imports) pending.push_back({imp.iri, file, imp.line});
    // Resolve what can be resolved now; the rest waits until every file has been read, since an
    // import may name an ontology that a later file of the same folder defines.
    for (auto& imp : imports) {
      if (auto target = resolve_import(catalog, imp.iri, file)) queue.push_back(*target);
    }
  }
  if (options.follow_imports) {
    for (const auto& imp : pending) {
      const std::string iri = trim_iri(imp.iri);
      if (std::find(ontology_iris.begin(), ontology_iris.end(), iri) != ontology_iris.end())
        continue;
      auto target = resolve_import(catalog, imp.iri, imp.from);
      std::error_code ec;
      if (target && fs::exists(*target, ec)) continue;
      impl.diagnostics.push_back(
          {target ? Severity::Error : Severity::Warning, imp.from.string(), imp.line, "import",
           target ? "owl:imports <" + imp.iri + ">: catalog names " + target->string() +
                        ", which does not exist"
                  : "owl:imports <" + imp.iri +
                        "> not loaded: no catalog entry and no sibling file (the network is "
                        "never used)"});
    }
  }
  (void)impl.materialise_all(false);
  impl.load_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  if (options.throw_on_error) throw_first_error(impl, first_diag);
  if (options.journal) open_journal(*options.journal);
}

KnowledgeBase KnowledgeBase::load(const std::vector<fs::path>& paths, const LoadOptions& options) {
  KnowledgeBase kb;
  kb.load_paths(paths, options);
  return kb;
}

}  // namespace airet::knowledge
