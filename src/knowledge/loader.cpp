// Loading Turtle / N-Triples (serd) and RDF/XML (raptor2), folders, and owl:imports through local
// catalogs. Both parsers have traps (docs/knowledge.md): serd crashes on very deep nesting and
// reports an undefined prefix without a line, raptor resolves XML external entities by default and
// loses line numbers on XML errors. So: nesting depth and NUL bytes are checked before parsing,
// positions are tracked here, and raptor runs with entity loading, network and file access off
// (and libxml2's external entity loader replaced by one that refuses everything). What is
// accepted and refused, and why, is in docs/knowledge.md; the byte-level checks in prescan.cpp.
#include <libxml/parser.h>
#include <raptor2/raptor2.h>
#include <serd/serd.h>
#include <tinyxml2.h>

#include <algorithm>
#include <chrono>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <sstream>

#include "airet/knowledge/vocabulary.hpp"
#include "image.hpp"
#include "impl.hpp"
#include "load_inputs.hpp"
#include "prescan.hpp"

namespace airet::knowledge {

namespace fs = std::filesystem;
using detail::CompactLocation;
using detail::FileText;
using detail::Impl;
using detail::LoadInputs;
using detail::must_be_xml;
using detail::PathKind;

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
  // Line of the last non-blank byte the parser has read (where the statement it reports ends):
  // newlines are counted once, lazily, from where the previous call stopped.
  std::size_t counted = 0;    // text[0, counted) is counted ...
  unsigned counted_line = 1;  // ... and holds counted_line - 1 newlines
  unsigned statement_line() {
    std::size_t end = pos;
    while (end > counted && (text[end - 1] == ' ' || text[end - 1] == '\t' ||
                             text[end - 1] == '\r' || text[end - 1] == '\n'))
      --end;
    if (end > counted) {
      const std::size_t last = end - 1;  // the last non-blank byte read
      const char* const stop = text.data() + last;
      for (const char* at = text.data() + counted;
           (at = static_cast<const char*>(
                std::memchr(at, '\n', static_cast<std::size_t>(stop - at)))) != nullptr;
           ++at)
        ++counted_line;
      counted = last;
    }
    return counted_line;
  }
  std::vector<Diagnostic> errors;
  std::vector<ImportRequest> imports;
  std::vector<std::string> ontology_iris;
  SerdEnv* env = nullptr;
  raptor_parser* raptor = nullptr;
  unsigned fed_line = 1;               // raptor: line of the chunk being parsed
  std::uint64_t generated_blanks = 0;  // raptor: blank nodes without rdf:nodeID, per document

  void error(unsigned at_line, std::string message, Severity severity = Severity::Error) {
    if (severity == Severity::Error &&
        std::count_if(errors.begin(), errors.end(),
                      [](const Diagnostic& d) { return d.severity == Severity::Error; }) >= 5)
      return;  // parsers report follow-on errors; the first few are the useful ones
    errors.push_back({severity, name, at_line, "syntax", std::move(message)});
  }

  // Triples are kept until the whole document is read: a document that turns out to be an
  // ontology already loaded (the .ttl beside its Protégé .owl) is then dropped as a whole.
  std::vector<std::pair<Triple, unsigned>> parsed;

  void add(TermId s, TermId p, TermId o, unsigned at_line) {
    const Triple t{s, p, o};
    parsed.emplace_back(t, at_line);
    if (p == impl.wk.owl_imports && impl.term(o).kind == TermKind::Iri)
      imports.push_back({impl.term(o).text, at_line});
    if (p == impl.wk.rdf_type && o == impl.wk.owl_ontology && impl.term(s).kind == TermKind::Iri)
      ontology_iris.push_back(impl.term(s).text);
    const Term& obj = impl.term(o);
    // A number was checked when its term was interned (has_number: valid for its datatype);
    // plain strings have nothing to check.
    if (obj.kind == TermKind::Literal && obj.datatype != kNoTerm && !obj.has_number &&
        obj.datatype != impl.wk.xsd_string && obj.datatype != impl.wk.rdf_lang_string) {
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

// ---- checks of what the parsers hand over -----------------------------------------------

// Every IRI, literal and language tag the parsers produce is valid UTF-8 (serd and raptor both
// let overlong forms through, and escapes can produce surrogates) and every language tag is a
// short BCP 47 tag; false (and an error) otherwise.
bool valid_text(FileParse& fp, std::string_view text, const char* what, unsigned at_line) {
  const std::string bad = detail::utf8_problem(text);
  if (bad.empty()) return true;
  fp.error(at_line, bad + " in " + what);
  return false;
}

bool valid_language(FileParse& fp, std::string_view tag, unsigned at_line) {
  if (tag.empty()) return true;
  const std::string bad = detail::language_tag_problem(tag);
  if (bad.empty()) return true;
  fp.error(at_line, bad);
  return false;
}

// ---- serd -----------------------------------------------------------------------------------

// serd pulls one byte per call (page size 1), so that when it reports a statement, everything it
// has read ends with that statement's last term; the statement's line is computed from there.
// Kept as small as possible: this runs once per byte of every Turtle file.
size_t serd_read(void* buf, size_t, size_t, void* stream) {
  auto* fp = static_cast<FileParse*>(stream);
  if (fp->pos == fp->text.size()) return 0;
  *static_cast<char*>(buf) = fp->text[fp->pos++];
  return 1;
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
  fp->error(error->line > 0 ? error->line : fp->statement_line(), message);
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
TermId serd_resource(FileParse& fp, const SerdNode* node, unsigned at) {
  if (node->type == SERD_BLANK)
    return !valid_text(fp,
                       std::string_view(reinterpret_cast<const char*>(node->buf), node->n_bytes),
                       "a blank node label", at)
               ? kNoTerm
               : fp.impl.intern_blank(
                     fp.blank_prefix +
                     std::string(reinterpret_cast<const char*>(node->buf), node->n_bytes));
  // Hot path of every triple: build the full IRI in a reused buffer, allocating nothing.
  thread_local std::string scratch;
  const std::string_view written(reinterpret_cast<const char*>(node->buf), node->n_bytes);
  if (node->type == SERD_URI &&
      serd_uri_string_has_scheme(node->buf))  // absolute: nothing to resolve
    return valid_text(fp, written, "an IRI", at) ? fp.impl.intern_iri(written) : kNoTerm;
  SerdChunk head{nullptr, 0}, tail{nullptr, 0};
  if (node->type == SERD_CURIE && serd_env_expand(fp.env, node, &head, &tail) == SERD_SUCCESS) {
    scratch.assign(reinterpret_cast<const char*>(head.buf), head.len)
        .append(reinterpret_cast<const char*>(tail.buf), tail.len);
    return valid_text(fp, scratch, "an IRI", at) ? fp.impl.intern_iri(scratch) : kNoTerm;
  }
  SerdNode expanded = serd_env_expand_node(fp.env, node);
  if (!expanded.buf) {
    const std::string text(reinterpret_cast<const char*>(node->buf), node->n_bytes);
    if (node->type == SERD_CURIE)
      fp.error(at, "undefined prefix '" + text.substr(0, text.find(':')) + ":' in " + text);
    else
      fp.error(at, "cannot resolve IRI <" + text + ">");
    return kNoTerm;
  }
  const std::string_view iri(reinterpret_cast<const char*>(expanded.buf), expanded.n_bytes);
  const TermId id = valid_text(fp, iri, "an IRI", at) ? fp.impl.intern_iri(iri) : kNoTerm;
  serd_node_free(&expanded);
  return id;
}

SerdStatus serd_on_statement(void* handle, SerdStatementFlags, const SerdNode*,
                             const SerdNode* subject, const SerdNode* predicate,
                             const SerdNode* object, const SerdNode* datatype,
                             const SerdNode* language) {
  auto* fp = static_cast<FileParse*>(handle);
  const unsigned at = fp->statement_line();
  const TermId s = serd_resource(*fp, subject, at);
  const TermId p = serd_resource(*fp, predicate, at);
  TermId o = kNoTerm;
  if (object->type == SERD_LITERAL) {
    TermId dt = kNoTerm;
    if (datatype && datatype->buf) {
      dt = serd_resource(*fp, datatype, at);
      if (dt == kNoTerm) return SERD_ERR_BAD_CURIE;
    }
    const std::string_view lang =
        language && language->buf
            ? std::string_view(reinterpret_cast<const char*>(language->buf), language->n_bytes)
            : std::string_view();
    const std::string_view lexical(reinterpret_cast<const char*>(object->buf), object->n_bytes);
    if (!valid_text(*fp, lexical, "a literal", at) || !valid_language(*fp, lang, at))
      return SERD_ERR_BAD_SYNTAX;
    o = fp->impl.intern_literal(lexical, dt, lang);
  } else {
    o = serd_resource(*fp, object, at);
  }
  if (s == kNoTerm || p == kNoTerm || o == kNoTerm) return SERD_ERR_BAD_CURIE;
  fp->add(s, p, o, at);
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
  // (serd 0.30 has no way to ask a paging reader where it is; a page of several bytes would
  // leave every triple's line unknown.)
  const SerdStatus st =
      serd_reader_read_source(reader, serd_read, serd_stream_error, &fp,
                              reinterpret_cast<const uint8_t*>(fp.name.c_str()), 1);
  if (st != SERD_SUCCESS && st != SERD_FAILURE &&
      std::none_of(fp.errors.begin(), fp.errors.end(),
                   [](const Diagnostic& d) { return d.severity == Severity::Error; }))
    fp.error(fp.statement_line(), reinterpret_cast<const char*>(serd_strerror(st)));
  serd_reader_free(reader);
  serd_env_free(fp.env);
  fp.env = nullptr;
}

// ---- raptor ---------------------------------------------------------------------------------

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
  // What raptor only warns about is an error here: an unknown rdf: name (a typo such as
  // rdf:abuot becomes a silent property), rdf:aboutEach (raptor then skips the rest of the
  // file), elements without a namespace (a file that is not RDF/XML), a near-miss RDF namespace.
  if (message->level >= RAPTOR_LOG_LEVEL_WARN) fp->error(at, text);
}

// The document being parsed by raptor (raptor_mutex is held): where the entity loader and the
// blank node generator below report.
FileParse* current_rdfxml = nullptr;

// libxml2 loads external entities through one global loader: replaced by one that never opens
// anything (raptor's own option does not cover external parameter entities). prescan_xml
// refuses such documents first; this is the guarantee behind it.
xmlParserInputPtr refuse_external_entity(const char* url, const char*, xmlParserCtxtPtr ctxt) {
  if (current_rdfxml) {
    const unsigned at = ctxt && ctxt->input && ctxt->input->line > 0
                            ? static_cast<unsigned>(ctxt->input->line)
                            : current_rdfxml->fed_line;
    current_rdfxml->error(at, "refused to open the external entity <" +
                                  std::string(url ? url : "") +
                                  "> (Airet never opens a file or URL named inside a document)");
  }
  return nullptr;
}

// Labels for blank nodes without rdf:nodeID: a per-document counter (so the graph does not
// depend on what was loaded before) written as digits, which no rdf:nodeID (an XML NCName) can
// be, so a document's own nodeID="genid1" never meets a generated one.
unsigned char* generate_blank_label(void*, unsigned char* user_label) {
  if (user_label) return user_label;
  const std::string label = std::to_string(current_rdfxml ? ++current_rdfxml->generated_blanks : 0);
  auto* out = static_cast<unsigned char*>(std::malloc(label.size() + 1));
  if (out) std::memcpy(out, label.c_str(), label.size() + 1);
  return out;
}

TermId raptor_iri(FileParse& fp, raptor_uri* uri) {
  std::size_t length = 0;
  const auto* bytes = raptor_uri_as_counted_string(uri, &length);
  const std::string_view iri(reinterpret_cast<const char*>(bytes), length);
  return valid_text(fp, iri, "an IRI", raptor_line(fp)) ? fp.impl.intern_iri(iri) : kNoTerm;
}

TermId raptor_resource(FileParse& fp, raptor_term* term) {
  switch (term->type) {
    case RAPTOR_TERM_TYPE_URI:
      return raptor_iri(fp, term->value.uri);
    case RAPTOR_TERM_TYPE_BLANK: {
      const std::string_view label(reinterpret_cast<const char*>(term->value.blank.string),
                                   term->value.blank.string_len);
      if (!valid_text(fp, label, "a blank node label", raptor_line(fp))) return kNoTerm;
      return fp.impl.intern_blank(fp.blank_prefix + std::string(label));
    }
    case RAPTOR_TERM_TYPE_LITERAL: {
      TermId dt = kNoTerm;
      if (term->value.literal.datatype) {
        dt = raptor_iri(fp, term->value.literal.datatype);
        if (dt == kNoTerm) return kNoTerm;
      }
      const std::string_view lang =
          term->value.literal.language
              ? std::string_view(reinterpret_cast<const char*>(term->value.literal.language),
                                 term->value.literal.language_len)
              : std::string_view();
      const std::string_view lexical(reinterpret_cast<const char*>(term->value.literal.string),
                                     term->value.literal.string_len);
      if (!valid_text(fp, lexical, "a literal", raptor_line(fp)) ||
          !valid_language(fp, lang, raptor_line(fp)))
        return kNoTerm;
      return fp.impl.intern_literal(lexical, dt, lang);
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

// One raptor world for the process, created once and never freed: freeing worlds races inside
// libxml2 (dependencies.md §3). Parsing is serialised by a mutex for the same reason.
std::mutex raptor_mutex;
raptor_world* raptor_world_instance() {
  static raptor_world* world = [] {
    raptor_world* w = raptor_new_world();
    raptor_world_open(w);
    xmlSetExternalEntityLoader(refuse_external_entity);
    raptor_world_set_generate_bnodeid_handler(w, nullptr, generate_blank_label);
    return w;
  }();
  return world;
}

void parse_rdfxml(FileParse& fp, const std::string& base_uri) {
  std::lock_guard lock(raptor_mutex);
  raptor_world* world = raptor_world_instance();
  raptor_world_set_log_handler(world, &fp, raptor_on_log);
  raptor_parser* parser = raptor_new_parser(world, "rdfxml");
  fp.raptor = parser;
  current_rdfxml = &fp;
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
  current_rdfxml = nullptr;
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
  // .rdf and .xml are RDF/XML: any markup goes to raptor, which says what is wrong with it
  if (first != std::string_view::npos && text[first] == '<' && (ext == ".rdf" || ext == ".xml"))
    return Syntax::RdfXml;
  return Syntax::Turtle;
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

void read_catalog(Catalog& catalog, const fs::path& path, std::vector<Diagnostic>& diagnostics,
                  LoadInputs& inputs, std::size_t max_bytes) {
  if (!catalog.read.insert(inputs.canonical(path)).second) return;
  if (inputs.kind(path) == PathKind::Missing) return;
  const FileText xml = inputs.read(path, max_bytes);
  tinyxml2::XMLDocument doc;
  if (xml.status != FileText::Status::Ok) {
    diagnostics.push_back({Severity::Error, path.string(), 0, "syntax",
                           xml.status == FileText::Status::TooLarge
                               ? "catalog larger than " + std::to_string(max_bytes) + " bytes"
                               : std::string("cannot read catalog")});
    return;
  }
  if (doc.Parse(xml.text.data(), xml.text.size()) != tinyxml2::XML_SUCCESS) {
    diagnostics.push_back({Severity::Error, path.string(),
                           static_cast<unsigned>(doc.ErrorLineNum()), "syntax",
                           std::string("malformed catalog: ") + doc.ErrorStr()});
    return;
  }
  // xml:base (on <catalog>, <group> or the entry itself) is the folder entries are relative to.
  auto local_path = [](std::string target) -> std::optional<std::string> {
    if (target.rfind("file://", 0) == 0)
      target = target.substr(7);
    else if (target.rfind("file:", 0) == 0)
      target = target.substr(5);
    if (target.find("://") != std::string::npos) return std::nullopt;  // never the network
    return target;
  };
  std::vector<std::pair<const tinyxml2::XMLElement*, fs::path>> stack;
  if (doc.RootElement()) stack.emplace_back(doc.RootElement(), path.parent_path());
  while (!stack.empty()) {
    auto [el, base] = stack.back();
    stack.pop_back();
    if (const char* xml_base = el->Attribute("xml:base")) {
      const auto local = local_path(xml_base);
      if (!local) continue;  // a base on the network: nothing under it is ever read
      base = fs::path(*local).is_absolute() ? fs::path(*local) : base / *local;
    }
    for (const auto* child = el->FirstChildElement(); child; child = child->NextSiblingElement())
      stack.emplace_back(child, base);
    if (std::string_view(el->Name()) != "uri") continue;
    const char* name = el->Attribute("name");
    const char* uri = el->Attribute("uri");
    if (!name || !uri) continue;
    const auto target = local_path(uri);
    if (!target) continue;
    fs::path file = fs::path(*target).is_absolute() ? fs::path(*target) : base / *target;
    catalog.entries.try_emplace(trim_iri(name), file);
  }
}

std::optional<fs::path> resolve_import(const Catalog& catalog, const std::string& iri,
                                       const fs::path& from, LoadInputs& inputs) {
  if (auto it = catalog.entries.find(trim_iri(iri)); it != catalog.entries.end()) return it->second;
  if (iri.rfind("file://", 0) == 0) return fs::path(iri.substr(7));
  const std::string trimmed = trim_iri(iri);
  const std::string segment = trimmed.substr(trimmed.find_last_of('/') + 1);
  if (segment.empty()) return std::nullopt;
  const fs::path dir = from.parent_path();
  for (const char* ext : {"", ".ttl", ".owl", ".rdf", ".nt"}) {
    const fs::path candidate = dir / (segment + ext);
    if (inputs.kind(candidate) == PathKind::Regular) return candidate;
  }
  return std::nullopt;
}

}  // namespace

// Parses one text into the graph; returns the imports it asks for.
static std::vector<ImportRequest> parse_text(
    Impl& impl, std::string_view text, Syntax syntax, const std::string& name,
    const std::string& base_uri, const LoadOptions& options,
    std::vector<std::string>* ontology_iris,
    std::unordered_map<std::string, std::string>* loaded_from) {
  impl.files.emplace_back(name);
  impl.reserve(text.size() / 40);  // ~40 bytes per triple in Turtle
  FileParse fp{impl,
               static_cast<std::uint32_t>(impl.files.size()),
               name,
               text,
               "f" + std::to_string(impl.files.size()) + "_",
               0,
               0,
               1,
               {},
               {},
               {},
               nullptr,
               nullptr,
               1,
               0,
               {}};
  const bool guessed = syntax == Syntax::Guess;
  if (guessed) syntax = syntax_of(name, text);
  const std::string unsupported = detail::unsupported_syntax(text);
  std::string patched;  // the text with serd's long-string defect worked around, if needed
  if (!unsupported.empty()) {
    fp.error(1, unsupported);
  } else if (guessed && syntax != Syntax::RdfXml && must_be_xml(name)) {
    fp.error(1, "not XML: a " + fs::path(name).extension().string() +
                    " file must be RDF/XML (Turtle belongs in a .ttl file)");
  } else if (syntax == Syntax::RdfXml) {
    const auto first = text.find("<Ontology");
    if (first != std::string_view::npos && text.find("<rdf:RDF") == std::string_view::npos) {
      fp.error(static_cast<unsigned>(std::count(
                   text.begin(), text.begin() + static_cast<std::ptrdiff_t>(first), '\n')) +
                   1,
               "OWL/XML is not supported; save the ontology as RDF/XML or Turtle");
    } else if (auto bad = detail::prescan_xml(
                   text, options.max_nesting_depth,
                   std::min(options.max_file_bytes, (std::size_t{1} << 20) + 16 * text.size()))) {
      fp.error(bad->line, bad->message);
    } else {
      parse_rdfxml(fp, base_uri);
    }
  } else {
    std::vector<std::size_t> quotes;
    auto bad = detail::prescan_turtle(text, options.max_nesting_depth, &quotes);
    if (!bad && syntax == Syntax::NTriples) bad = detail::prescan_ntriples(text);
    if (bad) {
      fp.error(bad->line, bad->message);
    } else {
      if (!quotes.empty()) {
        patched.reserve(text.size() + quotes.size());
        std::size_t from = 0;
        for (std::size_t q : quotes) {
          patched.append(text.substr(from, q - from)).push_back('\\');
          from = q;
        }
        patched.append(text.substr(from));
        fp.text = patched;
      }
      parse_serd(fp, syntax, base_uri);
    }
  }
  // The same ontology (by its owl:Ontology IRI) already loaded from another file. When this file
  // adds nothing (every triple without a blank node is already loaded: a .ttl beside its Protégé
  // .owl save), it is skipped with a warning. When it adds facts, the two files disagree and
  // neither can be dropped silently: an error naming both.
  if (loaded_from)
    for (const auto& o : fp.ontology_iris) {
      auto it = loaded_from->find(trim_iri(o));
      if (it == loaded_from->end() || it->second == name) continue;
      unsigned at = 1;
      for (const auto& [t, at_line] : fp.parsed)
        if (t.predicate == impl.wk.rdf_type && t.object == impl.wk.owl_ontology &&
            impl.term(t.subject).text == o) {
          at = at_line;
          break;
        }
      auto blank = [&](TermId id) { return impl.term(id).kind == TermKind::Blank; };
      std::size_t extra = 0;
      unsigned first_extra = 0;
      for (const auto& [t, at_line] : fp.parsed)
        if (!blank(t.subject) && !blank(t.object) && !(impl.flags(t) & detail::kAsserted)) {
          if (extra++ == 0) first_extra = at_line;
        }
      if (extra == 0) {
        impl.diagnostics.push_back(
            {Severity::Warning, name, at, "import",
             "ontology <" + o + "> is already loaded from " + it->second +
                 " and this file adds nothing to it; skipped (the same ontology in two files, "
                 "e.g. a .ttl beside its Protégé .owl)"});
      } else {
        impl.diagnostics.push_back(
            {Severity::Error, name, at, "import",
             "ontology <" + o + "> is already loaded from " + it->second +
                 ", but this file holds " + std::to_string(extra) +
                 " triple(s) that one does not (the first at line " + std::to_string(first_extra) +
                 "): two different versions of one ontology; keep one file, or give the other "
                 "its own ontology IRI"});
      }
      return {};
    }
  for (const auto& [t, at_line] : fp.parsed)
    impl.assert_triple(t, CompactLocation{fp.file_number, at_line});
  for (auto& d : fp.errors) impl.diagnostics.push_back(std::move(d));
  for (auto& o : fp.ontology_iris) {
    if (ontology_iris) ontology_iris->push_back(trim_iri(o));
    if (loaded_from) loaded_from->try_emplace(trim_iri(o), name);
  }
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
  impl_->forget_origin();
  impl_->image_status.clear();
  (void)parse_text(*impl_, text, syntax, name, "file:///" + name, options, nullptr, nullptr);
  (void)impl_->materialise_all(false);
  impl_->load_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  if (options.throw_on_error) throw_first_error(*impl_, first_diag);
}

void KnowledgeBase::load_paths(const std::vector<fs::path>& paths, const LoadOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  Impl& impl = *impl_;
  impl.forget_origin();
  impl.image_status.clear();
  // The image of the same load (same files, same bytes, same options), when a cache is given
  // and this knowledge base holds nothing yet; it stands for everything up to the journal.
  std::optional<detail::ImageCache> cache;
  std::string key;
  if (!options.image_cache.empty()) {
    if (!impl.is_fresh()) {
      impl.image_status = "not used: the knowledge base already holds knowledge";
    } else if ((cache = detail::ImageCache::open(options.image_cache, &impl.image_status))) {
      key = detail::image_key(paths, options);
      if (auto loaded = cache->load(key, &impl.image_status)) {
        impl.copy_state_from(*loaded);
        impl.load_ms =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                .count();
        impl.entailment_ms = 0;
        if (options.journal) open_journal(*options.journal);
        return;
      }
    }
  }
  detail::LoadInputs inputs(cache ? &cache->digester() : nullptr);

  const std::size_t first_diag = impl.diagnostics.size();
  Catalog catalog;
  for (const auto& c : options.catalogs) {
    if (inputs.kind(c) == PathKind::Missing)
      impl.diagnostics.push_back(
          {Severity::Error, c.string(), 0, "import", "catalog file does not exist"});
    read_catalog(catalog, c, impl.diagnostics, inputs, options.max_file_bytes);
  }

  std::vector<fs::path> queue;
  for (const auto& p : paths) {
    const PathKind kind = inputs.kind(p);
    if (kind == PathKind::Directory) {
      const auto inside = inputs.loadable_files(p);
      if (inside.empty())
        impl.diagnostics.push_back({Severity::Warning, p.string(), 0, "syntax",
                                    "folder holds no .ttl, .nt, .owl, .rdf or .xml file"});
      queue.insert(queue.end(), inside.begin(), inside.end());
    } else if (kind == PathKind::Regular) {
      queue.push_back(p);
    } else {
      impl.diagnostics.push_back(
          {Severity::Error, p.string(), 0, "syntax", "no such file or folder"});
    }
  }

  std::unordered_set<std::string> loaded;
  std::vector<std::string> ontology_iris;
  std::unordered_map<std::string, std::string> ontology_files;  // ontology IRI -> file
  struct PendingImport {
    std::string iri;
    fs::path from;
    unsigned line;
  };
  std::vector<PendingImport> pending;
  for (std::size_t qi = 0; qi < queue.size(); ++qi) {
    const fs::path file = queue[qi];
    if (!loaded.insert(inputs.canonical(file)).second) continue;
    read_catalog(catalog, file.parent_path() / "catalog-v001.xml", impl.diagnostics, inputs,
                 options.max_file_bytes);
    const FileText read = inputs.read(file, options.max_file_bytes);
    if (read.status == FileText::Status::TooLarge) {
      impl.diagnostics.push_back(
          {Severity::Error, file.string(), 0, "syntax",
           "file larger than " + std::to_string(options.max_file_bytes) + " bytes"});
      continue;
    }
    if (read.status != FileText::Status::Ok) {
      impl.diagnostics.push_back({Severity::Error, file.string(), 0, "syntax", "cannot read file"});
      continue;
    }
    auto imports =
        parse_text(impl, read.text, Syntax::Guess, file.string(), file_uri(fs::absolute(file)),
                   options, &ontology_iris, &ontology_files);
    if (!options.follow_imports) continue;
    for (auto& imp : imports) pending.push_back({imp.iri, file, imp.line});
    // Resolve what can be resolved now; the rest waits until every file has been read, since an
    // import may name an ontology that a later file of the same folder defines.
    for (auto& imp : imports) {
      if (auto target = resolve_import(catalog, imp.iri, file, inputs)) queue.push_back(*target);
    }
  }
  if (options.follow_imports) {
    for (const auto& imp : pending) {
      const std::string iri = trim_iri(imp.iri);
      if (std::find(ontology_iris.begin(), ontology_iris.end(), iri) != ontology_iris.end())
        continue;
      auto target = resolve_import(catalog, imp.iri, imp.from, inputs);
      if (target && inputs.kind(*target) != PathKind::Missing) continue;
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
  if (cache) cache->store(key, impl, inputs.questions(), &impl.image_status);
  if (options.throw_on_error) throw_first_error(impl, first_diag);
  if (options.journal) open_journal(*options.journal);
}

KnowledgeBase KnowledgeBase::load(const std::vector<fs::path>& paths, const LoadOptions& options) {
  KnowledgeBase kb;
  kb.load_paths(paths, options);
  return kb;
}

}  // namespace airet::knowledge
